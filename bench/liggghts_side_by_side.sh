#!/usr/bin/env bash
# Side-by-side benchmark: the same deck in biotill (`biotill sim`,
# THREADS threads) and in LIGGGHTS 3.8 (`biotill sim --engine liggghts`,
# `mpirun -np NP`), on the same cores. The case: N spheres r = 4 mm
# (density 2600, E = 5 MPa, Poisson 0.37; soil-soil e 0.22, mu 0.5, EPSD2
# mu_r 0.28, SJKR k 10 540 J/m^3; soil-steel e 0.36, mu 0.5, mu_r 0.17, k
# 1 500 J/m^3; Hertz-Mindlin throughout) poured into a 0.6 x 0.3 m box and
# settled once in biotill (settle.yaml, particles.csv); then the IT245 blade
# (`biotill blade it245`, DEM settings bevel=off bend_step=15) turns at RPM
# about a horizontal shaft across the box, its tip DEPTH_MM below the bed
# surface, for STEPS steps of dt = 1e-4 s (2 500 = one revolution at 240 rpm),
# both engines starting from the same settled particles (till.yaml, one deck
# for both). Both use the deck's neighbour skin (0.25 x the diameter, 2 mm)
# and rebuild when a particle has moved half of it (LIGGGHTS: neighbor 0.002
# bin, neigh_modify delay 0 = check every step).
# SKIN_MM sets the skin of the timed run for both (the settling keeps 2 mm).
# Prints particle-steps/s of each engine (run loop only: biotill's time loop,
# LIGGGHTS' "Loop time"), the mean torque about the shaft and the bed's
# kinetic energy with their sd over the run, and last `ratio <biotill/liggghts>`.
#
# Usage: bench/liggghts_side_by_side.sh [BUILD_DIR] [OUT_DIR]
# Env: N (60000) STEPS (2500) SETTLE_TIME (0.8 s) RPM (240) DEPTH_MM (100)
#      THREADS (2) NP (2) SKIN_MM (2: neighbour skin of the timed run, both engines); smoke test: N=3000 STEPS=200 SETTLE_TIME=0.3
#      (a thin bed: the tip depth is then capped at 80 % of the bed height).
# Needs: BUILD_DIR/biotill, liggghts + mpirun (scripts/install-deps.sh), python3.
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-liggghts_side_by_side}
N=${N:-60000}
STEPS=${STEPS:-2500}
SETTLE_TIME=${SETTLE_TIME:-0.8}
RPM=${RPM:-240}
DEPTH_MM=${DEPTH_MM:-100}
THREADS=${THREADS:-2}
NP=${NP:-2}
SKIN_MM=${SKIN_MM:-2}
BIN=$(cd "$BUILD" && pwd)/biotill
[ -x "$BIN" ] || { echo "no $BIN: build biotill first" >&2; exit 2; }
command -v liggghts >/dev/null || { echo "no liggghts on PATH (scripts/install-deps.sh)" >&2; exit 2; }
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
cd "$OUT"

# Materials and laws, shared by both decks.
cat > laws.yaml <<'EOF'
materials:
  - {name: soil, density: 2600, youngs_modulus: 5.0e6, poisson_ratio: 0.37}
  - {name: steel, density: 7865, youngs_modulus: 2.0e11, poisson_ratio: 0.3}
contacts:
  - {materials: [soil, soil], normal: hertz, tangential: history, cohesion: sjkr, rolling: epsd2,
     restitution: 0.22, friction: 0.5, rolling_friction: 0.28, cohesion_energy_density: 10540}
  - {materials: [soil, steel], normal: hertz, tangential: history, cohesion: sjkr, rolling: epsd2,
     restitution: 0.36, friction: 0.5, rolling_friction: 0.17, cohesion_energy_density: 1500}
templates:
  - {name: soil8, material: soil, radius: 0.004}
walls:
  - {type: box, min: [0, 0, 0], max: [0.6, 0.3, 0.75], material: steel}
time_step: {dt: 1.0e-4}
neighbour: {skin: 0.002}
EOF

# 1. Pour and settle once (biotill). Loose random fill at solid fraction
# 0.25: the region height follows from N.
FILL_TOP=$(python3 -c "import math; print(f'{0.005 + max(0.03, $N*4/3*math.pi*0.004**3/(0.25*0.59*0.29)):.4f}')")
{ cat laws.yaml; cat <<EOF
duration: $SETTLE_TIME
threads: $THREADS
outputs: {timeseries_interval: 0.05, particles_csv: true}
insertions:
  - {template: soil8, region: {type: box, min: [0.005, 0.005, 0.005], max: [0.595, 0.295, $FILL_TOP]}, count: $N}
EOF
} > settle.new.yaml
# Settle again only when the settling deck changed (or never ran).
if [ ! -f bed/particles.csv ] || ! cmp -s settle.new.yaml settle.yaml; then
  mv settle.new.yaml settle.yaml
  echo "== settling $N spheres for $SETTLE_TIME s (biotill, $THREADS threads)" >&2
  "$BIN" --quiet sim settle.yaml --out bed > bed.log
else
  rm -f settle.new.yaml
fi

# 2. The IT245 blade, turned so that its tip points forward (+x) at shaft
# height (out of the soil at t = 0), centred across the box; the shaft
# height puts the tip DEPTH_MM below the settled surface.
"$BIN" --quiet blade it245 --set bevel=off --set bend_step=15 --out it245_frame.obj > /dev/null
read -r SURFACE SHAFT_Z DEPTH < <(python3 - "$DEPTH_MM" <<'PY'
import math, sys
depth = float(sys.argv[1]) * 1e-3
rows = [l.split(',') for l in open('bed/particles.csv') if not l.startswith('#')][1:]
# surface: mean top of the highest 2 % of the spheres
tops = sorted(float(r[4]) + float(r[5]) for r in rows)
k = max(1, len(tops) // 50)
surface = sum(tops[-k:]) / k
V, F = [], []
for l in open('it245_frame.obj'):
    p = l.split()
    if not p: continue
    if p[0] == 'v': V.append([float(x) for x in p[1:4]])
    elif p[0] == 'f': F.append([q.split('/')[0] for q in p[1:4]])
R, psi = 0.0, 0.0
for x, y, z in V:
    if x * x + z * z > R: R, psi = x * x + z * z, math.atan2(x, -z)
R = math.sqrt(R) * 1e-3
a = psi - 0.5 * math.pi  # rotate about +y: tip to +x at shaft height (tillage/src/rotary.cpp)
ca, sa = math.cos(a), math.sin(a)
ys = [v[1] for v in V]; yc = 0.5 * (min(ys) + max(ys))
if depth > 0.8 * surface:
    print(f"bench: depth {depth*1e3:.0f} mm capped at 80 % of the {surface*1e3:.0f} mm bed", file=sys.stderr)
    depth = 0.8 * surface
with open('it245.obj', 'w') as o:
    o.write('# IT245, tip forward at shaft height, shaft axis through the origin, mm\n')
    for x, y, z in V: o.write(f"v {x*ca + z*sa:.9g} {y - yc:.9g} {-x*sa + z*ca:.9g}\n")
    for f in F: o.write('f ' + ' '.join(f) + '\n')
print(f"{surface:.6f} {surface + R - depth:.6f} {depth:.6f}")
PY
)
DURATION=$(python3 -c "print($STEPS * 1e-4)")
# The run's neighbour skin (SKIN_MM; the settling deck keeps 2 mm).
SKIN=$(python3 -c "print($SKIN_MM * 1e-3)")
{ sed "s/neighbour: {skin: 0.002}/neighbour: {skin: $SKIN}/" laws.yaml; cat <<EOF
duration: $DURATION
threads: $THREADS
outputs: {timeseries_interval: 0.001}
insertions:
  - {template: soil8, file: bed/particles.csv}
meshes:
  - file: it245.obj
    unit: mm
    material: steel
    offset: [0.3, 0.15, $SHAFT_Z]
    rotation: {point: [0.3, 0.15, $SHAFT_Z], axis: [0, 1, 0], rpm: $RPM}
EOF
} > till.yaml
echo "== bed surface $SURFACE m, shaft at z = $SHAFT_Z m (tip $DEPTH m deep), $STEPS steps at $RPM rpm" >&2

# 3. The same deck in both engines.
echo "== biotill, $THREADS threads" >&2
"$BIN" --quiet sim till.yaml --threads "$THREADS" --out biotill > biotill.log
echo "== LIGGGHTS 3.8, mpirun -np $NP" >&2
"$BIN" --quiet sim till.yaml --engine liggghts --np "$NP" --out liggghts > liggghts.log

python3 - "$THREADS" "$NP" <<'PY'
import json, statistics as st, sys
def series(d):
    L = [l.strip().split(',') for l in open(d + '/timeseries.csv') if not l.startswith('#')]
    h = L[0]
    return {k: [float(r[i]) for r in L[1:]] for i, k in enumerate(h)}
res = {}
for eng in ('biotill', 'liggghts'):
    s = series(eng)
    j = json.load(open(eng + '/summary.json'))
    res[eng] = j['particle_steps_per_s']
    T, K = s['it245_Taxis_Nm'], s['kinetic_energy_J']
    # Drive torque: the shaft's torque against the soil's (soil torque on the blade is negative).
    print(f"{eng}: {j['particles']} particles, {j['step']} steps, {j['particle_steps_per_s']:.4g} particle-steps/s; "
          f"torque about the shaft {-st.mean(T):.3f} N m (sd {st.pstdev(T):.3f}); "
          f"bed kinetic energy {st.mean(K):.4g} J (sd {st.pstdev(K):.3g})")
print(f"biotill {sys.argv[1]} threads vs LIGGGHTS mpirun -np {sys.argv[2]}")
print(f"ratio {res['biotill'] / res['liggghts']:.3f}")
PY
