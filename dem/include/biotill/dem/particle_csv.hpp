#pragma once
// particles.csv: every sphere of a simulation in id order (id, material
// index, centre, radius, velocity, spin; SI units, column names with units).
// Written by the run driver (RunOptions::particles_csv, deck key
// outputs.particles_csv) and by the LIGGGHTS runner; read back by the deck
// key insertions[].file, so a bed settled once starts any number of runs.
#include <filesystem>
#include <string>
#include <vector>

#include "biotill/dem/simulation.hpp"

namespace biotill::dem {

struct ParticleRow {
  std::int64_t id = 0;
  int material = 0;
  Vec3 x, v, w;        ///< m, m/s, rad/s
  double radius = 0;   ///< m
};

/// The header row of particles.csv.
const char* particle_csv_header();
/// Writes rows (in the given order) atomically; `comment` lines go first as
/// '#' lines. Throws IoError.
void write_particle_csv(const std::filesystem::path& file, const std::vector<ParticleRow>& rows,
                        const std::string& comment);
/// The spheres of `sim` in id order. InputError when it holds clumps (their
/// member spheres are not free particles).
std::vector<ParticleRow> particle_rows(const Simulation& sim);

}  // namespace biotill::dem
