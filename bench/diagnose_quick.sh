#!/usr/bin/env bash
# Issue 7 acceptance benchmark: `biotill diagnose` on a 10-condition data set
# at quick scale (seed 000 Table 9 speed series, IT245 and bionic, 160-320 rpm,
# 100 mm; samples/diagnose/seed000_table9_edem_speed.csv) from empty caches,
# on 2 workers; must finish in under 15 minutes. The bionic blade is built
# from the sample claw as in `make demo`. Not part of `make test`.
#   bench/diagnose_quick.sh BUILD_DIR [OUT_DIR] [WORKERS]
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-out/bench/diagnose_quick}
WORKERS=${3:-2}
BIN="$BUILD/biotill"
rm -rf "$OUT"
mkdir -p "$OUT/blades"
echo "== blades (sample claw -> bionic; IT245), DEM mesh settings"
"$BIN" --quiet extract samples/claw_sample.jpg --out "$OUT/claw" --length-mm 60 --fit-outer poly:6 --fit-inner poly:4 >/dev/null
"$BIN" --quiet blade it245 --set bevel=off --set bend_step=15 --out "$OUT/blades/it245_dem.stl" >/dev/null
"$BIN" --quiet blade bionic --fit-outer "$OUT/claw/fit_outer.json" --fit-inner "$OUT/claw/fit_inner.json" \
  --set bevel=off --set bend_step=15 --out "$OUT/blades/bionic_dem.stl" >/dev/null
cat > "$OUT/deck.yaml" <<YAML
blade: it245
blade-meshes:
  it245: blades/it245_dem.stl
  bionic: blades/bionic_dem.stl
soil: yrd-loam
scale: quick
YAML
echo "== biotill diagnose (10 conditions, quick scale, $WORKERS workers, empty caches)"
start=$(date +%s.%N)
"$BIN" diagnose --measured samples/diagnose/seed000_table9_edem_speed.csv --deck "$OUT/deck.yaml" \
  --workers "$WORKERS" --bed-cache "$OUT/bed-cache" --out "$OUT/report" 2> "$OUT/diagnose.log"
end=$(date +%s.%N)
python3 - "$OUT/report/summary.json" "$start" "$end" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
wall = float(sys.argv[3]) - float(sys.argv[2])
print(f"conditions {j['conditions']}, runs computed {j['jobs']['computed']} ({j['jobs']['compute_seconds']:.0f} s of "
      f"simulation), wall {wall:.0f} s = {wall / 60:.1f} min; named: {j['named']}")
sys.exit(0 if wall < 15 * 60 else 1)
PY
