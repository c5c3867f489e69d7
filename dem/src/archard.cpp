#include "biotill/dem/archard.hpp"

#include <cmath>
#include <string>

#include "biotill/common/error.hpp"

namespace biotill::dem {

double archard_overlap_ratio(double H, double Estar, bool as_printed) {
  if (!(H > 0)) throw InputError("particle hardness H_e = " + std::to_string(H) + " must be > 0 Pa");
  if (!(Estar > 0)) throw InputError("E* = " + std::to_string(Estar) + " must be > 0 Pa");
  const double s = M_PI * H / (6.0 * Estar);  // (delta/R)^(1/2), eqs 19-21
  return as_printed ? s : s * s;
}

double archard_wear_constant_from_ratio(double x, double phi, double Estar) {
  if (!(phi > 0)) throw InputError("wear removal ratio phi = " + std::to_string(phi) + " must be > 0");
  if (!(Estar > 0)) throw InputError("E* = " + std::to_string(Estar) + " must be > 0 Pa");
  if (!(x > 0 && x < 1))
    throw InputError("Archard: indentation delta/R = " + std::to_string(x) +
                     " must be in (0, 1) (hardness too large for E*?)");
  const double s = std::sqrt(x), x32 = x * s;
  return 3.0 * phi * (std::asin(s) - s + x32) / (4.0 * Estar * x32);
}

double archard_wear_constant(double H, double phi, double Estar, bool as_printed) {
  return archard_wear_constant_from_ratio(archard_overlap_ratio(H, Estar, as_printed), phi, Estar);
}

}  // namespace biotill::dem
