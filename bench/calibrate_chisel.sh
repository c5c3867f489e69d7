#!/usr/bin/env bash
# Issue 7 acceptance benchmark: `biotill calibrate` of the quick chisel test
# (yrd-loam, 1.0 x 0.3 x 0.25 m bin, 220 mm, 0.94 m/s) to seed 000's field
# draft, 712 N (measured 712 +- 73 N), from an empty job and bed cache on 2
# workers: Plackett–Burman screening, steepest ascent, CCD, response surface,
# validation run. Prints the wall time, jobs, stages and the validation error;
# exits 1 when the validation is more than 5 % off the target or the wall time
# exceeds 30 min. Not part of `make test` (it keeps both cores busy ~20 min).
#   bench/calibrate_chisel.sh BUILD_DIR [OUT_DIR] [WORKERS]
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-out/bench/calibrate_chisel}
WORKERS=${3:-2}
TARGET=712
MAX_WALL_S=1800
MAX_ERROR_PERCENT=5
PARAMS="$(cd "$(dirname "$0")/.." && pwd)/samples/studies/chisel_params.yaml"
rm -rf "$OUT"  # empty cache: every job and every bed is computed
mkdir -p "$OUT"
echo "== $(date -u +%FT%TZ), $(nproc) cores, load before: $(cut -d' ' -f1-3 /proc/loadavg)"
# The machine may be shared: sample the 1-min load every 30 s during the run.
( while sleep 30; do cut -d' ' -f1 /proc/loadavg; done ) > "$OUT/load.txt" &
sampler=$!
trap 'kill $sampler 2>/dev/null || true' EXIT
start=$(date +%s.%N)
/usr/bin/time -f "%U %S" -o "$OUT/cpu.txt" \
  "$BUILD/biotill" calibrate --test chisel --target draft_N=$TARGET --params "$PARAMS" \
  --workers "$WORKERS" --bed-cache "$OUT/beds" --out "$OUT/run" 2> >(tee "$OUT/stderr.log" >&2)
end=$(date +%s.%N)
echo "== load after: $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$OUT/run/summary.json" "$start" "$end" "$MAX_WALL_S" "$MAX_ERROR_PERCENT" "$OUT/cpu.txt" "$OUT/load.txt" \
  "$WORKERS" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
wall = float(sys.argv[3]) - float(sys.argv[2])
max_wall, max_err = float(sys.argv[4]), float(sys.argv[5])
cpu = sum(float(x) for x in open(sys.argv[6]).read().split())
loads = [float(x) for x in open(sys.argv[7]).read().split()]
if loads:
    print(f"load during the run (1-min average, every 30 s): mean {sum(loads) / len(loads):.2f}, max {max(loads):.2f}")
print(f"CPU {cpu:.0f} s = {cpu / wall:.2f} cores of the {sys.argv[8]} workers on average")
for s in j["stages"]:
    print(f"  {s['stage']:<10} {s['computed']:3d} computed {s['cached']:3d} cached {s['wall_seconds']:7.1f} s")
print(f"significant: {', '.join(j['significant'])}; ascent best step {j['ascent']['best_step']}; "
      f"CCD {j['ccd']['runs']} runs, R2 {j['ccd']['analysis']['r2']:.3f}")
print("calibrated: " + ", ".join(f"{k} = {v:.6g}" for k, v in j["solution"]["params"].items()))
v = j["validation"]
print(f"surface prediction {j['solution']['predicted']:.1f}; validation {v['value']:.1f} N "
      f"({v['relative_error_percent']:+.2f} % of {j['target']['value']:g} N)")
print(f"jobs: {j['jobs']['computed']} computed, {j['jobs']['cached']} cached, "
      f"{j['jobs']['compute_seconds']:.0f} s of job time; wall {wall:.0f} s ({wall / 60:.1f} min)")
ok = abs(v["relative_error_percent"]) <= max_err and wall <= max_wall
print("PASS" if ok else f"FAIL (limits: |error| <= {max_err:g} %, wall <= {max_wall:g} s)")
sys.exit(0 if ok else 1)
PY
