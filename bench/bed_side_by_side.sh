#!/usr/bin/env bash
# Side-by-side bed preparation: N spheres of the hm-cohesive-loam soil (4 mm
# radius x U[0.95, 1.05] in biotill, 4 mm in LIGGGHTS; density 2600, E 5 MPa,
# Poisson 0.37; Hertz-Mindlin, soil-soil e 0.22, mu 0.5, EPSD2 mu_r 0.28,
# SJKR 10 540 J/m^3; soil-steel e 0.36, mu 0.5, mu_r 0.17, SJKR 1 500 J/m^3)
# poured into a LENGTH x WIDTH mm steel box and settled, on the same cores.
#   biotill:  `biotill bed --soil hm-cohesive-loam --scale paper --count N`:
#             loose random fill, settle until the 99th-percentile speed is
#             below 0.05 m/s and the RMS speed below 0.02 m/s, trim to
#             DEPTH_MM, settle again (the whole preparation, timed).
#   LIGGGHTS: insert/pack of N spheres at -0.5 m/s in one go, then STEPS
#             steps of 1e-4 s (the fixed settle a LIGGGHTS user would run).
# Prints each engine's wall time, particles, kinetic energy at the end and
# the packing height (mean top of the highest 2 % of the spheres), and last
# `ratio <liggghts wall / biotill wall>` (> 1: biotill is faster).
#
# Usage: bench/bed_side_by_side.sh [BUILD_DIR] [OUT_DIR]
# Env: N (80000) LENGTH_MM (800) WIDTH_MM (300) DEPTH_MM (169) STEPS (7000)
#      THREADS (1) NP (1); smoke test: N=4000 LENGTH_MM=300 WIDTH_MM=150 DEPTH_MM=60 STEPS=3000
# Needs: BUILD_DIR/biotill, liggghts + mpirun (scripts/install-deps.sh), python3.
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-bed_side_by_side}
N=${N:-80000}
LENGTH_MM=${LENGTH_MM:-800}
WIDTH_MM=${WIDTH_MM:-300}
DEPTH_MM=${DEPTH_MM:-169}
STEPS=${STEPS:-7000}
THREADS=${THREADS:-1}
NP=${NP:-1}
BIN=$(cd "$BUILD" && pwd)/biotill
[ -x "$BIN" ] || { echo "no $BIN: build biotill first" >&2; exit 2; }
command -v liggghts >/dev/null || { echo "no liggghts on PATH (scripts/install-deps.sh)" >&2; exit 2; }
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
cd "$OUT"
echo "== $(date -u +%F) $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"

# 1. biotill: the whole bed preparation, no cache.
echo "== biotill bed, $N spheres, $THREADS thread(s)" >&2
T0=$(date +%s.%N)
"$BIN" bed --soil hm-cohesive-loam --scale paper --bin "${LENGTH_MM}x${WIDTH_MM}x${DEPTH_MM}" --count "$N" \
  --threads "$THREADS" --no-cache --out biotill 2> biotill.log | tee biotill.txt
T1=$(date +%s.%N)

# 2. LIGGGHTS: insert/pack into the box above the floor, fixed settle.
python3 - "$N" "$LENGTH_MM" "$WIDTH_MM" "$STEPS" > pour.in <<'PY'
import sys
n, L, W, steps = int(sys.argv[1]), float(sys.argv[2]) / 1e3, float(sys.argv[3]) / 1e3, int(sys.argv[4])
r = 0.004
# Insertion region: the whole box width, tall enough for solid fraction 0.25.
h = n * 4 / 3 * 3.14159265 * r**3 / (0.25 * (L - 2 * r) * (W - 2 * r))
top = 0.01 + h + 0.02
law = "model hertz tangential history cohesion sjkr rolling_friction epsd2"
print(f"""# {n} spheres poured by insert/pack and settled {steps} steps of 1e-4 s (bench/bed_side_by_side.sh)
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
hard_particles yes
region domain block 0 {L} 0 {W} 0 {top + 0.05} units box
create_box 2 domain
neighbor 0.002 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5.0e6 2.054e11
fix m2 all property/global poissonsRatio peratomtype 0.37 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.22 0.36 0.36 0.36
fix m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
fix m5 all property/global coefficientRollingFriction peratomtypepair 2 0.28 0.17 0.17 0.17
fix m6 all property/global cohesionEnergyDensity peratomtypepair 2 10540 1500 1500 1500
pair_style gran {law}
pair_coeff * *
timestep 1.0e-4
fix gravi all gravity 9.81 vector 0 0 -1
fix w0 all wall/gran {law} primitive type 2 zplane 0
fix w1 all wall/gran {law} primitive type 2 xplane 0
fix w2 all wall/gran {law} primitive type 2 xplane {L}
fix w3 all wall/gran {law} primitive type 2 yplane 0
fix w4 all wall/gran {law} primitive type 2 yplane {W}
fix pts all particletemplate/sphere 15485863 atom_type 1 density constant 2600 radius constant {r}
fix pdd all particledistribution/discrete 32452843 1 pts 1.0
region ins block {r} {L - r} {r} {W - r} 0.01 {top} units box
fix ins all insert/pack seed 49979687 distributiontemplate pdd vel constant 0 0 -0.5 insert_every once overlapcheck yes all_in yes particles_in_region {n} region ins
fix integr all nve/sphere
compute ke all ke
thermo 500
thermo_style custom step atoms c_ke cpu
run {steps}
write_dump all custom final.dump id radius x y z vx vy vz
""")
PY
echo "== LIGGGHTS 3.8, $N spheres, $STEPS steps, mpirun -np $NP" >&2
T2=$(date +%s.%N)
mpirun --allow-run-as-root --oversubscribe -np "$NP" liggghts -in pour.in -log liggghts.log > liggghts.out 2>&1 ||
  { tail -20 liggghts.out >&2; exit 1; }
T3=$(date +%s.%N)

python3 - "$T0" "$T1" "$T2" "$T3" <<'PY'
import json, sys
t0, t1, t2, t3 = map(float, sys.argv[1:5])
b = json.load(open("biotill/bed.json"))
rows = []
with open("final.dump") as f:
    lines = f.read().splitlines()
i = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS")))
cols = lines[i].split()[2:]
for l in lines[i + 1:]:
    v = dict(zip(cols, map(float, l.split())))
    rows.append(v)
tops = sorted(r["z"] + r["radius"] for r in rows)
k = max(1, len(tops) // 50)
height = sum(tops[-k:]) / k
m = 2600 * 4 / 3 * 3.14159265 * 0.004**3
ke = sum(0.5 * m * (r["vx"]**2 + r["vy"]**2 + r["vz"]**2) for r in rows)
bw, lw = t1 - t0, t3 - t2
print(f"biotill:  {b['particles']} particles after trimming to {b['bin_m'][2]*1e3:.0f} mm, bulk density "
      f"{b['bulk_density_kg_m3']:.0f} kg/m^3, settled in {b['settle_time_s']:.3g} s simulated, KE {b['kinetic_energy_J']:.3g} J, "
      f"wall {bw:.1f} s")
print(f"LIGGGHTS: {len(rows)} particles, packing height {height*1e3:.1f} mm, KE {ke:.3g} J at the end, wall {lw:.1f} s")
print(f"ratio {lw / bw:.3f}")
PY
