#pragma once
// Shared set-ups of the validation cases (internal to dem/src/validation/).
// Soil-like material E = 1e7 Pa, nu = 0.3, rho = 2600 kg/m^3, yield 7e4 Pa;
// R = 4 mm spheres unless a case says otherwise. SI units.
#include <array>
#include <string>
#include <vector>

#include "biotill/dem/contact_table.hpp"
#include "biotill/dem/mesh_wall.hpp"
#include "biotill/dem/simulation.hpp"
#include "biotill/dem/validation.hpp"

namespace biotill::dem::validation {

inline Material soil() { return Material{"soil", 2600, 1e7, 0.3, 7e4}; }
inline ContactTable soil_table(const ContactModelSpec& s) { return ContactTable({soil()}, s); }
/// Solid sphere mass, kg.
double sphere_mass(double radius, double density = 2600);

/// Flat floor z = z0 over [-L, L]^2 as an n x n grid of squares, each split
/// along its (+x,+y) diagonal: every interior node is shared by six triangles.
MeshWall floor_mesh(double L, int n, int material, double z0 = 0);

/// Steps until the sphere with id 0 has touched and left every contact (at
/// most max_steps). Returns its z velocity then; 'duration' gets the number
/// of steps in contact times dt and 'max_contacts' the largest number of
/// simultaneous contacts.
double run_impact(Simulation& sim, double* duration = nullptr, int* max_contacts = nullptr,
                  long max_steps = 200000);

/// Check builders (case_name filled in by the registry).
ValidationCheck rel_check(std::string quantity, std::string unit, double measured, double expected,
                          double tolerance);
ValidationCheck abs_check(std::string quantity, std::string unit, double measured, double expected,
                          double tolerance);

// One function per file of this folder; registry.cpp concatenates them.
std::vector<ValidationCase> impact_cases();        // impact.cpp
std::vector<ValidationCase> mesh_cases();          // mesh.cpp
std::vector<ValidationCase> contact_law_cases();   // contact_laws.cpp
std::vector<ValidationCase> incline_cases();       // incline.cpp
std::vector<ValidationCase> energy_cases();        // energy.cpp
std::vector<ValidationCase> clump_cases();         // clumps.cpp

}  // namespace biotill::dem::validation
