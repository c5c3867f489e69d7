#!/usr/bin/env bash
# Angle of repose of the poured (lifted-cylinder) heap in biotill and in
# LIGGGHTS 3.8 for three sliding/rolling friction sets, same deck in both
# (biotill dem-heap writes the LIGGGHTS data file, STL and input deck).
# Usage: scripts/repose_vs_liggghts.sh [BUILD_DIR] [OUT_DIR] [extra dem-heap options...]
# Needs: BUILD_DIR/biotill, liggghts (Debian package liggghts), /usr/bin/time, python3.
# Writes OUT_DIR/table.md and per-set folders with both codes' outputs.
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-repose_vs_liggghts}
shift $(( $# > 2 ? 2 : $# )) || true
EXTRA=("$@")
BIN="$BUILD/biotill"
LIGGGHTS=${LIGGGHTS:-liggghts}
[ -x "$BIN" ] || { echo "no $BIN: build biotill first" >&2; exit 2; }
command -v "$LIGGGHTS" >/dev/null || { echo "no $LIGGGHTS on PATH (apt-get install liggghts)" >&2; exit 2; }
SETS=${SETS:-"0.3,0.05 0.5,0.15 0.7,0.3"}
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
BIN=$(cd "$(dirname "$BIN")" && pwd)/biotill

for s in $SETS; do
  mu=${s%,*}; mur=${s#*,}
  d="$OUT/mu${mu}_mur${mur}"
  mkdir -p "$d"
  opts=(--friction "$mu" --rolling-friction "$mur" "${EXTRA[@]}")
  echo "== mu = $mu, mu_r = $mur" >&2
  /usr/bin/time -f "%e %U" -o "$d/time_biotill.txt" \
    "$BIN" --quiet dem-heap "${opts[@]}" --threads 1 --json > "$d/biotill.json"
  "$BIN" --quiet dem-heap "${opts[@]}" --liggghts-dir "$d/liggghts"
  ( cd "$d/liggghts" && /usr/bin/time -f "%e %U" -o ../time_liggghts.txt \
      "$LIGGGHTS" -in in.heap > log.liggghts 2>&1 )
  "$BIN" --quiet dem-heap "${opts[@]}" --from-dump "$d/liggghts/heap.dump" --json > "$d/liggghts.json"
done

python3 - "$OUT" $SETS > "$OUT/table.md" <<'PY'
import json, sys, os
out, sets = sys.argv[1], sys.argv[2:]
print("| mu | mu_r | biotill angle (deg) | R^2 | LIGGGHTS angle (deg) | R^2 | difference (deg) | "
      "biotill heap R, H (mm) | LIGGGHTS heap R, H (mm) | biotill wall / CPU (s) | LIGGGHTS wall / CPU (s) |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for s in sets:
    mu, mur = s.split(",")
    d = os.path.join(out, f"mu{mu}_mur{mur}")
    b = json.load(open(os.path.join(d, "biotill.json")))
    l = json.load(open(os.path.join(d, "liggghts.json")))
    tb = open(os.path.join(d, "time_biotill.txt")).read().split()
    tl = open(os.path.join(d, "time_liggghts.txt")).read().split()
    print(f"| {mu} | {mur} | {b['angle_deg']:.1f} | {b['r_squared']:.3f} | {l['angle_deg']:.1f} | "
          f"{l['r_squared']:.3f} | {b['angle_deg'] - l['angle_deg']:+.1f} | "
          f"{1e3*b['heap_radius_m']:.0f}, {1e3*b['heap_height_m']:.1f} | "
          f"{1e3*l['heap_radius_m']:.0f}, {1e3*l['heap_height_m']:.1f} | "
          f"{float(tb[0]):.0f} / {float(tb[1]):.0f} | {float(tl[0]):.0f} / {float(tl[1]):.0f} |")
PY
cat "$OUT/table.md"
