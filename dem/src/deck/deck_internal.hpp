#pragma once
// Parts of parse_deck that live in their own files (internal).
#include <yaml-cpp/yaml.h>

#include "biotill/dem/deck.hpp"
#include "yaml_reader.hpp"

namespace biotill::dem::detail {

/// meshes[]: reads each file (unit -> m), checks it is a closed 2-manifold
/// (or at least manifold with allow_open), and its motion.
void parse_meshes(const Reader& r, const YAML::Node& root, Deck& d);
/// meshes[]: track_loads, wear_constant and groups (triangle indices
/// checked against the file's triangle count).
void parse_mesh_wear(const Reader& r, const YAML::Node& n, const Where& w, DeckMesh& m);
/// bonds[]: parameters (all > 0) and two known particle materials.
void parse_bonds(const Reader& r, const YAML::Node& root, Deck& d);
/// insertions[].file: the spheres of a particle CSV (x_m, y_m, z_m,
/// radius_m; optional vx_m_s vy_m_s vz_m_s wx_rad_s wy_rad_s wz_rad_s), path
/// relative to the deck; radii must lie in the template's size range (so the
/// Rayleigh time step holds for them). particle_file.cpp.
void load_particle_file(const Reader& r, const YAML::Node& n, const Where& w, const Deck& d, DeckInsertion& ins);
/// time_step: explicit dt checked against the Rayleigh time of the smallest
/// particle, or a fraction of it.
void resolve_time_step(const Reader& r, const YAML::Node& root, Deck& d);

}  // namespace biotill::dem::detail
