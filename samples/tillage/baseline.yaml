# Seed 000's baseline (240 rpm, 0.5 m/s, 100 mm) with the IT245 blade in the
# calibrated Yellow River Delta loam at quick scale:
#   biotill till samples/tillage/baseline.yaml --out out/baseline
# Keys are the long options of `biotill till` (see --help for units and
# defaults); the command line wins over the deck. Lengths: depth in mm, bin in mm.
blade: it245
soil: yrd-loam
scale: quick
rpm: 240
speed: 0.5
depth: 100
rotation: forward
steady-revolutions: 1
vtk-frames: 20
threads: 2
