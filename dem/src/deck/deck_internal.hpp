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
/// time_step: explicit dt checked against the Rayleigh time of the smallest
/// particle, or a fraction of it.
void resolve_time_step(const Reader& r, const YAML::Node& root, Deck& d);

}  // namespace biotill::dem::detail
