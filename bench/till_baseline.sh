#!/usr/bin/env bash
# Issue 5 acceptance benchmark: seed 000's baseline single-blade run (IT245,
# 240 rpm, 0.5 m/s, 100 mm, yrd-loam) on a bed of >= 50 000 particles of the
# paper's size (8 mm diameter x U[0.95, 1.05]) in a 500 x 250 x 160 mm bin;
# the bed is prepared once and cached, the run is timed (wall s, from the
# run's summary.json and the shell). Not part of `make test`.
#   bench/till_baseline.sh BUILD_DIR [OUT_DIR] [THREADS]
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-out/bench/till_baseline}
THREADS=${3:-2}
mkdir -p "$OUT"
args=(till --blade it245 --soil yrd-loam --scale paper --bin 500x250x160 --rpm 240 --speed 0.5 --depth 100
      --vtk-frames 0 --threads "$THREADS" --cache "$OUT/bed-cache")
if ! ls "$OUT/bed-cache"/bed-*.bin >/dev/null 2>&1; then
  echo "== bed (prepared once, then from the cache)"
  "$BUILD/biotill" --quiet "${args[@]}" --out "$OUT/warmup" >/dev/null
fi
echo "== timed run, $THREADS threads"
start=$(date +%s.%N)
"$BUILD/biotill" --quiet "${args[@]}" --out "$OUT/run"
end=$(date +%s.%N)
python3 - "$OUT/run/summary.json" "$start" "$end" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
s = j["setup"]
wall = float(sys.argv[3]) - float(sys.argv[2])
n, steps = s["soil"]["particles"], s["steps"]
print(f"particles {n}, steps {steps}, run {s['wall_s']:.1f} s ({n * steps / s['wall_s'] / 1e6:.2f} M particle-steps/s), "
      f"command {wall:.1f} s wall (bed from the cache, outputs included); "
      f"mean torque {j['metrics']['drive_torque_mean']['value']:.3f} N m")
PY
