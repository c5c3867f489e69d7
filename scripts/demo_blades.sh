#!/usr/bin/env bash
# Blade stage of the main job (called at the end of scripts/demo.sh):
# fitted claw curves -> bionic blade (seed 000) and the IT245 reference,
# both meshes checked, and a PNG of both in three orthographic views.
#   scripts/demo_blades.sh BUILD_DIR DEMO_DIR   (DEMO_DIR holds fit_outer.json, fit_inner.json)
set -euo pipefail
BUILD=${1:-build}
DEMO=${2:-out/demo}
BIN="$BUILD/biotill"
OUT="$DEMO/blades"
mkdir -p "$OUT"
echo "== biotill blade it245 (reference)"
"$BIN" blade it245 --out "$OUT/it245.stl"
echo "== biotill blade bionic (IT245 with the claw's inner curve as side cutting edge)"
"$BIN" blade bionic --fit-outer "$DEMO/fit_outer.json" --fit-inner "$DEMO/fit_inner.json" --out "$OUT/bionic.stl"
# The same two blades as DEM meshes for the tillage stage (docs/tillage.md
# "DEM blade settings": no 1 mm bevel, 15 deg bend facets).
"$BIN" blade it245 --set bevel=off --set bend_step=15 --out "$OUT/it245_dem.stl" >/dev/null
"$BIN" blade bionic --fit-outer "$DEMO/fit_outer.json" --fit-inner "$DEMO/fit_inner.json" --set bevel=off \
  --set bend_step=15 --out "$OUT/bionic_dem.stl" >/dev/null
echo "== biotill blade bionic --set mode=literal (seed 000: extrude 11 mm, trim above F, scale)"
"$BIN" blade bionic --set mode=literal --fit-outer "$DEMO/fit_outer.json" --fit-inner "$DEMO/fit_inner.json" \
  --out "$OUT/bionic_literal.stl"
for m in it245 bionic; do
  echo "== biotill mesh-check $OUT/$m.stl"
  "$BIN" mesh-check "$OUT/$m.stl" | tail -1
done
"$BIN" blade-views "$OUT/bionic.stl" "$OUT/it245.stl" --name "bionic (claw inner curve)" --name "IT245 reference" \
  --out "$OUT/blades.png"
echo
echo "Blades in $OUT/:"
echo "  bionic.stl it245.stl bionic_literal.stl   meshes (binary STL, mm, shaft axis y) + .json sidecars"
echo "  blades.png                                both blades in three orthographic views with their dimensions"
