# Calibration parameters of the chisel draft test (biotill calibrate).
# Screening levels: seed 000 (Zhao et al. 2026, INMATEH 78) Table 3, the
# Plackett–Burman lower/upper limits of the seven DEM parameters X1..X7
# (high/low ratio <= 2.5, §5.2). Units are the test's (Pa, J/m^3); the
# 11-column, 12-run design adds 4 dummy columns (the paper's A, B, C, D).
parameters:
  - {name: soil_soil_friction,          symbol: X1, low: 0.4,   high: 0.7,   unit: "-"}
  - {name: soil_soil_rolling_friction,  symbol: X2, low: 0.15,  high: 0.3,   unit: "-"}
  - {name: soil_steel_friction,         symbol: X3, low: 0.3,   high: 0.6,   unit: "-"}
  - {name: soil_steel_rolling_friction, symbol: X4, low: 0.15,  high: 0.35,  unit: "-"}
  - {name: yield_strength,              symbol: X5, low: 30000, high: 70000, unit: Pa}
  - {name: cohesion_energy_density,     symbol: X6, low: 7000,  high: 15000, unit: J/m^3}
  - {name: adhesion_energy_density,     symbol: X7, low: 500,   high: 1200,  unit: J/m^3}
pb_runs: 12
