# A small soil bin cut by one rotating, advancing blade (seed 000 soil
# parameters: hysteretic spring + linear cohesion, 8 mm particles 0.95-1.05).
# SI units; the mesh file is in mm (meshes[].unit). Key reference: docs/deck.md.
duration: 0.5                # s
seed: 1
threads: 2
gravity: [0, 0, -9.81]       # m/s^2
time_step:
  rayleigh_fraction: 0.2     # of the smallest particle's Rayleigh time
neighbour:
  skin: 0                    # 0 = engine default
outputs:
  timeseries_interval: 0.001 # s
  vtk_interval: 0.01         # s
  checkpoint_interval: 0.1   # s

materials:
  - name: soil
    density: 2600            # kg/m^3, seed 000 Table 2
    shear_modulus: 1.82e6    # Pa
    poisson_ratio: 0.37
    yield_strength: 41402    # Pa, seed 000 calibrated
  - name: steel
    density: 7865
    shear_modulus: 7.9e10
    poisson_ratio: 0.3
    yield_strength: 3.5e8

contacts:
  - materials: [soil, soil]
    normal: hysteretic_spring
    tangential: history
    cohesion: edem_linear_v1
    rolling: edem_standard
    restitution: 0.22
    friction: 0.65
    rolling_friction: 0.225
    cohesion_energy_density: 2415   # J/m^3
    tangential_stiffness_factor: 0.95
  - materials: [soil, steel]
    normal: hysteretic_spring
    tangential: history
    cohesion: edem_linear_v1
    rolling: edem_standard
    restitution: 0.36
    friction: 0.74
    rolling_friction: 0.25
    cohesion_energy_density: 2142   # J/m^3
    tangential_stiffness_factor: 0.95

templates:
  - name: soil8
    material: soil
    radius: 0.004            # m (8 mm diameter)
    size:
      distribution: uniform
      min: 0.95
      max: 1.05

insertions:
  - template: soil8
    region:
      type: box
      min: [0.005, 0.005, 0.005]
      max: [0.395, 0.195, 0.1]
    count: 3000
    placement: random

walls:
  - type: box
    min: [0, 0, 0]
    max: [0.4, 0.2, 0.4]
    material: steel

meshes:
  - file: blade_plate.obj
    unit: mm
    material: steel
    offset: [0.13, 0.1, 0.2]  # m: the shaft axis passes through here
    rotation:
      point: [0.13, 0.1, 0.2] # m
      axis: [0, 1, 0]        # positive: down-cut for travel +x
      rpm: 250
      ramp_time: 0.05        # s
    translation:
      velocity: [0.25, 0, 0] # m/s forward travel (trochoid with the rotation)
    wear_constant: 1.4e-7    # 1/Pa, Archard alpha_s (seed 002): wear columns, cell data, blade_plate_triangles.csv
