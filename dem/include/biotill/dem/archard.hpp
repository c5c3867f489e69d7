#pragma once
// Archard wear constant from particle hardness, seed 002 eqs 16-22 (the
// EDEM "Relative Wear"/Archard set-up). SI in, SI out: H_e and E* in Pa give
// alpha_s in 1/Pa = m^2/N (W_v m^3 = alpha_s F_n[N] l[m], eq 9). The paper's
// own numbers are in mm, N and MPa, where alpha_s comes out in mm^2/N
// (1 mm^2/N = 1e-6 m^2/N). See docs/VALIDATION.md "DEM wear".
namespace biotill::dem {

/// delta_n / R_p from eqs 19-21: H_e = 3 P_m, P_m = (2/pi) E* (delta/R)^(1/2),
/// hence delta/R = (pi H_e / (6 E*))^2. The paper prints eq 22 without the
/// square; as_printed = true returns pi H_e / (6 E*) instead.
double archard_overlap_ratio(double hardness, double Estar, bool as_printed = false);

/// Eq 18: alpha_s = 3 phi [asin(x^1/2) - x^1/2 + x^3/2] / (4 E* x^3/2),
/// x = delta/R (= phi A_0 / F_n with A_0 eq 16, F_n eq 17). Throws
/// InputError unless 0 < x < 1 (the indentation geometry of eq 12), phi > 0, E* > 0.
double archard_wear_constant_from_ratio(double x, double phi, double Estar);

/// Eqs 18 + 22: alpha_s (1/Pa) from hardness H_e (Pa), removal ratio phi
/// (seed 002: 0.84) and the particle-wall E* (Pa).
double archard_wear_constant(double hardness, double phi, double Estar, bool as_printed = false);

}  // namespace biotill::dem
