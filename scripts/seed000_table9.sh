#!/usr/bin/env bash
# Seed 000 Table 9 at quick scale: the IT245 and the bionic blade in one
# cached yrd-loam bed, rpm series 160-320 at 100 mm and depth series 60-140 mm
# at 240 rpm (0.5 m/s), two steady revolutions each; writes
# OUT/table9_ours.csv (ours beside the paper's DEM torques) and prints it.
#   scripts/seed000_table9.sh BUILD_DIR OUT_DIR BIONIC_STL [THREADS]
# BIONIC_STL: the bionic blade with the DEM mesh settings, as `make demo`
# writes it (out/demo/blades/bionic_dem.stl: --set bevel=off --set bend_step=15).
# The paper's values: tillage/data/seed000_dem_torque_table9.csv.
set -euo pipefail
BUILD=${1:?build dir}
OUT=${2:?output dir}
BIONIC=${3:?bionic blade STL (e.g. out/demo/blades/bionic_dem.stl from make demo)}
THREADS=${4:-2}
BIN="$BUILD/biotill"
HERE=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$OUT"
run() {  # blade rpm depth
  local name=$1 rpm=$2 depth=$3 blade=$1
  [ "$name" = bionic ] && blade=$BIONIC
  local dir="$OUT/$name-${rpm}rpm-${depth}mm"
  if [ ! -f "$dir/summary.json" ]; then
    "$BIN" --quiet till --blade "$blade" --soil yrd-loam --scale quick --rpm "$rpm" --speed 0.5 --depth "$depth" \
      --steady-revolutions 2 --wall-slots 32 --vtk-frames 0 --threads "$THREADS" --cache "$OUT/bed-cache" --out "$dir" >/dev/null
  fi
}
for b in it245 bionic; do
  for rpm in 160 200 240 280 320; do run $b $rpm 100; done
  for d in 60 80 120 140; do run $b 240 $d; done
done
python3 - "$OUT" "$HERE/tillage/data/seed000_dem_torque_table9.csv" <<'PY'
import csv, json, sys
out, ref = sys.argv[1], sys.argv[2]
rows = [r for r in csv.DictReader(l for l in open(ref) if not l.startswith("#"))]
def ours(blade, rpm, depth):
    j = json.load(open(f"{out}/{blade}-{rpm}rpm-{depth}mm/summary.json"))
    m = j["metrics"]
    return m["drive_torque_mean"]["value"], m["drive_torque_peak"]["value"], j["setup"]["soil"]["particles"]
with open(f"{out}/table9_ours.csv", "w") as f:
    f.write("# seed 000 Table 9 (EDEM, paper scale) beside biotill (quick scale, yrd-loam, 2 steady revolutions)\n")
    f.write("series,rpm,depth_mm,paper_IT_Nm,ours_IT_Nm,ours_IT_peak_Nm,paper_bionic_Nm,ours_bionic_Nm,ours_bionic_peak_Nm\n")
    print(f"{'series':6} {'rpm':>4} {'mm':>4} | {'IT paper':>8} {'ours':>6} {'peak':>6} | {'bio paper':>9} {'ours':>6} {'peak':>6}")
    for r in rows:
        rpm, d = int(r["rpm"]), int(r["depth_mm"])
        it, itp, n = ours("it245", rpm, d)
        bi, bip, _ = ours("bionic", rpm, d)
        f.write(f"{r['series']},{rpm},{d},{r['torque_IT_Nm']},{it:.4f},{itp:.3f},{r['torque_bionic_Nm']},{bi:.4f},{bip:.3f}\n")
        print(f"{r['series']:6} {rpm:4} {d:4} | {float(r['torque_IT_Nm']):8.1f} {it:6.2f} {itp:6.1f} | "
              f"{float(r['torque_bionic_Nm']):9.1f} {bi:6.2f} {bip:6.1f}")
print(f"particles: {n}; table: {out}/table9_ours.csv")
PY
