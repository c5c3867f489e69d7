#!/usr/bin/env bash
# Tillage stage of the main job (called at the end of scripts/demo.sh): the
# bionic blade and the IT245 reference of the blade stage tilled in the same
# cached quick-scale bed of seed 000's soil at its baseline (240 rpm,
# 0.5 m/s, 100 mm); prints both mean torques and the difference in per cent.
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
python3 - "$OUT" <<'PY'
import json, sys
out = sys.argv[1]
t = {b: json.load(open(f"{out}/{b}/summary.json"))["metrics"]["drive_torque_mean"]["value"] for b in ("it245", "bionic")}
print(f"mean drive torque: IT245 {t['it245']:.2f} N m, bionic {t['bionic']:.2f} N m, "
      f"bionic - IT245 = {100 * (t['bionic'] - t['it245']) / t['it245']:+.1f} %")
print("(quick scale: for comparing blades in one bed, not the paper's absolute torques; docs/tillage.md)")
PY
echo "Tillage results in $OUT/it245/ and $OUT/bionic/: summary.json (every metric with its unit), timeseries.csv,"
echo "  plots $OUT/it245/torque_vs_angle.png, three_axis.png, disturbed_profiles.png (same names for bionic/),"
echo "  ParaView $OUT/it245/vtk/soil.pvd + blade.pvd"
