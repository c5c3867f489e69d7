#!/usr/bin/env bash
# Tillage stage of the main job (called at the end of scripts/demo.sh): the
# bionic blade and the IT245 reference of the blade stage tilled in the same
# cached quick-scale bed of seed 000's soil at its baseline (240 rpm,
# 0.5 m/s, 100 mm), then both compared on three beds: the difference in per
# cent with its 95 % interval.
#   scripts/demo_till.sh BUILD_DIR DEMO_DIR   (DEMO_DIR/blades holds bionic_dem.stl, it245_dem.stl:
#   the demo's blades with the DEM mesh settings, no bevel)
set -euo pipefail
BUILD=${1:-build}
DEMO=${2:-out/demo}
BIN="$BUILD/biotill"
OUT="$DEMO/till"
CACHE="$DEMO/bed-cache"
mkdir -p "$OUT"
for b in it245 bionic; do
  echo "== biotill till --blade $DEMO/blades/${b}_dem.stl (yrd-loam, quick scale, 240 rpm, 0.5 m/s, 100 mm)"
  "$BIN" till --blade "$DEMO/blades/${b}_dem.stl" --soil yrd-loam --scale quick --rpm 240 --speed 0.5 --depth 100 \
    --threads 2 --cache "$CACHE" --out "$OUT/$b"
done
# The difference with its interval: both blades on three beds (the first is
# the one tilled above, from the cache).
echo "== biotill compare --blade it245_dem.stl --blade bionic_dem.stl --beds 3 (same soil and run)"
"$BIN" compare --blade "$DEMO/blades/it245_dem.stl" --blade "$DEMO/blades/bionic_dem.stl" --beds 3 \
  --steady-revolutions 2 --soil yrd-loam --scale quick --rpm 240 --speed 0.5 --depth 100 --threads 2 \
  --cache "$CACHE" --out "$OUT/compare"
echo "(quick scale: for comparing blades, not the paper's absolute torques; docs/tillage.md)"
echo "Tillage results in $OUT/it245/ and $OUT/bionic/: summary.json (every metric with its unit), timeseries.csv,"
echo "  comparison in $OUT/compare/: compare.json, compare_runs.csv, torque_vs_angle.png"
echo "  plots $OUT/it245/torque_vs_angle.png, three_axis.png, disturbed_profiles.png (same names for bionic/),"
echo "  ParaView $OUT/it245/vtk/soil.pvd + blade.pvd"
