#!/usr/bin/env bash
# Diagnosis stage of the main job (called at the end of scripts/demo.sh): the
# demo's IT245 and bionic blades, simulated one blade at a time at quick
# scale as in the tillage stage, against seed 000's soil-bin shaft torques of
# the 10-blade rollers (272.2 and 223.7 N m, i.e. 27.22 and 22.37 N m per
# blade; samples/measured/seed000_soil_bin.csv). Prints the two-line
# verdict and the report path.
#   scripts/demo_diagnose.sh BUILD_DIR DEMO_DIR   (DEMO_DIR/blades holds it245_dem.stl, bionic_dem.stl)
set -euo pipefail
BUILD=${1:-build}
DEMO=${2:-out/demo}
BIN="$BUILD/biotill"
OUT="$DEMO/diagnose"
mkdir -p "$OUT"
cat > "$OUT/deck.yaml" <<YAML
# Base deck of the demo's diagnosis: the tillage stage's set-up (yrd-loam, quick scale, the preset's bin).
blade: it245
blade-meshes:
  it245: ../blades/it245_dem.stl
  bionic: ../blades/bionic_dem.stl
soil: yrd-loam
scale: quick
YAML
echo "== biotill diagnose --measured samples/measured/seed000_soil_bin.csv --deck $OUT/deck.yaml"
"$BIN" diagnose --measured samples/measured/seed000_soil_bin.csv --deck "$OUT/deck.yaml" --workers 2 \
  --bed-cache "$DEMO/bed-cache" --out "$OUT/report" 2> "$OUT/diagnose.log"
