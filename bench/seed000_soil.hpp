#pragma once
// Seed 000 Table 2 soil (initial values) shared by the DEM benchmarks:
// G = 1.82 MPa, nu = 0.37, rho = 2600; Hertz-Mindlin + SJKR + EPSD2,
// e = 0.22, mu = 0.5, mu_r = 0.28, k_coh = 10540 J/m^3.
#include "biotill/dem/contact_table.hpp"

namespace bench_dem {

inline biotill::dem::Material seed000_soil() {
  const double nu = 0.37, G = 1.82e6;
  return {"soil", 2600, 2 * G * (1 + nu), nu};
}

inline biotill::dem::ContactModelSpec seed000_soil_law() {
  using namespace biotill::dem;
  ContactModelSpec s;
  s.normal = NormalModel::hertz;
  s.tangential = TangentialModel::history;
  s.cohesion = CohesionModel::sjkr;
  s.rolling = RollingModel::epsd2;
  s.restitution = 0.22;
  s.friction = 0.5;
  s.rolling_friction = 0.28;
  s.cohesion_energy_density = 10540;
  return s;
}

}  // namespace bench_dem
