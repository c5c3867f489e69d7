#!/usr/bin/env bash
# Particle-size convergence of the tillage torque on seed 000's baseline:
# IT245 (DEM settings), 240 rpm, 0.5 m/s, 100 mm, forward, seed 000's
# calibrated yrd-loam, one bin (LENGTH x WIDTH x DEPTH mm) for every particle
# diameter in DIAMETERS (mm; 8 = the paper's: --scale paper --radius-scale
# d/8), BEDS bed seeds each, STEADY steady revolutions per run. Prints per
# diameter: particles, mean drive torque over the beds with its 95 % t
# interval, the bed-to-bed sd and the pooled bite-to-bite sd, and the ratio
# to the finest diameter's mean; writes OUT/convergence.csv.
#
# Usage: bench/particle_size_convergence.sh [BUILD_DIR] [OUT_DIR]
# Env: DIAMETERS ("16 12 10 8") BEDS (3) STEADY (2) LENGTH_MM (600) WIDTH_MM (250) DEPTH_MM (200) THREADS (2)
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-particle_size_convergence}
DIAMETERS=${DIAMETERS:-16 12 10 8}
BEDS=${BEDS:-3}
STEADY=${STEADY:-2}
LENGTH_MM=${LENGTH_MM:-600}
WIDTH_MM=${WIDTH_MM:-250}
DEPTH_MM=${DEPTH_MM:-200}
THREADS=${THREADS:-2}
BIN=$(cd "$BUILD" && pwd)/biotill
[ -x "$BIN" ] || { echo "no $BIN: build biotill first" >&2; exit 2; }
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
echo "== $(date -u +%F) $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $THREADS threads"
for d in $DIAMETERS; do
  scale=$(python3 -c "print($d / 8)")
  for s in $(seq 1 "$BEDS"); do
    dir="$OUT/d${d}-seed${s}"
    [ -f "$dir/summary.json" ] && continue
    echo "== ${d} mm, bed seed $s" >&2
    "$BIN" --quiet till --blade it245 --soil yrd-loam --scale paper --radius-scale "$scale" \
      --bin "${LENGTH_MM}x${WIDTH_MM}x${DEPTH_MM}" --rpm 240 --speed 0.5 --depth 100 --steady-revolutions "$STEADY" \
      --seed "$s" --wall-slots 32 --vtk-frames 0 --threads "$THREADS" --cache "$OUT/beds" --out "$dir" > /dev/null
  done
done
python3 - "$OUT" "$BEDS" "$STEADY" $DIAMETERS <<'PY'
import csv, json, math, sys
out, beds, steady = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
diams = [float(x) for x in sys.argv[4:]]
T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262, 10: 2.228}
rows = []
for d in diams:
    means, bite_var, bite_df, parts, wall = [], 0.0, 0, [], 0.0
    for s in range(1, beds + 1):
        dd = f"{out}/d{d:g}-seed{s}"
        j = json.load(open(f"{dd}/summary.json"))
        m = j["metrics"]
        means.append(m["drive_torque_mean"]["value"])
        parts.append(j["setup"]["soil"]["particles"])
        wall += j["setup"]["wall_s"]["value"] if isinstance(j["setup"].get("wall_s"), dict) else j["setup"].get("wall_s", 0)
        t0, t1 = m["drive_torque_window_begin"]["value"], m["drive_torque_window_end"]["value"]
        per = (t1 - t0) / steady
        bites = [[] for _ in range(steady)]
        for r in csv.DictReader(l for l in open(f"{dd}/timeseries.csv") if not l.startswith("#")):
            t = float(r["t_s"])
            if t0 <= t <= t1:
                bites[min(steady - 1, int((t - t0) / per))].append(float(r["drive_torque_Nm"]))
        bm = [sum(b) / len(b) for b in bites if b]
        if len(bm) > 1:
            mu = sum(bm) / len(bm)
            bite_var += sum((x - mu) ** 2 for x in bm)
            bite_df += len(bm) - 1
    n = len(means)
    mean = sum(means) / n
    sd = math.sqrt(sum((x - mean) ** 2 for x in means) / (n - 1)) if n > 1 else float("nan")
    half = T975.get(n - 1, 1.96) * sd / math.sqrt(n) if n > 1 else float("nan")
    rows.append((d, sum(parts) / n, mean, half, sd, math.sqrt(bite_var / bite_df) if bite_df else float("nan"), means))
finest = rows[-1][2]
with open(f"{out}/convergence.csv", "w") as f:
    f.write("# IT245, 240 rpm, 0.5 m/s, 100 mm, yrd-loam (seed 000 calibrated), bench/particle_size_convergence.sh\n")
    f.write("diameter_mm,particles,mean_torque_Nm,ci95_half_Nm,sd_bed_Nm,sd_bite_Nm,ratio_to_finest,per_bed_Nm\n")
    for d, p, mean, half, sd, sb, means in rows:
        f.write(f"{d:g},{p:.0f},{mean:.4f},{half:.4f},{sd:.4f},{sb:.4f},{mean / finest:.4f},{' '.join(f'{x:.4f}' for x in means)}\n")
print("diameter mm | particles | mean torque N m (95 % CI) | sd bed | sd bite | / finest")
for d, p, mean, half, sd, sb, means in rows:
    print(f"{d:g} | {p:.0f} | {mean:.3f} [{mean - half:.3f}, {mean + half:.3f}] | {sd:.3f} | {sb:.3f} | {mean / finest:.3f}")
PY
