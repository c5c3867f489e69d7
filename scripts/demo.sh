#!/usr/bin/env bash
# The main job so far (make demo): photo -> claw edges -> fitted curves, as
# seed 000 does it (outer edge: 6th-order polynomial, inner edge: 4th-order),
# plus the best model by AICc for both edges.
set -euo pipefail
BUILD=${1:-build}
BIN="$BUILD/biotill"
PHOTO=samples/claw_sample.jpg
OUT=out/demo
# The sample claw's tip-to-base chord is taken as 60 mm (a brown bear's fore
# claw is 50-80 mm along the chord); it sets the mm scale.
LENGTH_MM=60

rm -rf "$OUT"
echo "== biotill extract $PHOTO"
"$BIN" extract "$PHOTO" --out "$OUT" --length-mm "$LENGTH_MM" --fit-outer poly:6 --fit-inner poly:4
for edge in outer inner; do
  echo "== biotill fit $OUT/aligned/$edge.csv --model auto"
  "$BIN" fit "$OUT/aligned/$edge.csv" --model auto --out "$OUT/fit_${edge}_auto.json" --plot "$OUT/fit_${edge}_auto.png"
done
echo
echo "== blades from the fitted curves"
bash scripts/demo_blades.sh "$BUILD" "$OUT"
echo
echo "== both blades tilled in one soil bin"
bash scripts/demo_till.sh "$BUILD" "$OUT"
echo
echo "== the simulation against seed 000's soil-bin measurement"
bash scripts/demo_diagnose.sh "$BUILD" "$OUT"
echo
echo "Results in $OUT/:"
echo "  overlay_fit.png    photo with the extracted edges and the fitted curves (seed 000 models)"
echo "  montage.png        the stages side by side (photo, gray, binary, morphology, filled, edges)"
echo "  inner.csv outer.csv contour.csv   edges in the image frame (mm); aligned/ in the claw frame"
echo "  fit_outer.json fit_inner.json     poly:6 / poly:4 fits (coefficients, R^2, AICc, 95 % CIs)"
echo "  fit_*_auto.json/.png              best model by AICc for each edge"
echo "  extract.json       scale, tip, base, areas, thresholds, warnings"
echo "  blades/            bionic blade and the IT245 reference (STL + JSON sidecars), blades.png (three views)"
echo "  till/              both blades tilled in the same bed: summary.json (torque, forces, power, disturbance, mixing, wear), timeseries.csv, PNG plots, vtk/"
echo "  diagnose/report/   simulation vs seed 000's soil bin: report.md (errors, residuals, candidate causes), CSVs, PNGs"
