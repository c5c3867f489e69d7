#pragma once
// YAML simulation decks (docs/deck.md): parsing and validation into a Deck,
// and the Deck -> Simulation builder. SI units inside; mesh files are in
// millimetres unless the deck says otherwise. Every key has a unit, a default
// and a doc line in one registry (src/deck/keys.cpp), rendered by
// deck_keys_markdown().
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "biotill/dem/contact/parallel_bond.hpp"
#include "biotill/dem/contact_table.hpp"
#include "biotill/dem/insertion.hpp"
#include "biotill/dem/materials.hpp"
#include "biotill/dem/simulation.hpp"

namespace biotill::dem {

struct DeckOutputs {
  double timeseries_interval_s = 1e-3;  ///< 0 = off
  double vtk_interval_s = 0;            ///< 0 = off
  double checkpoint_interval_s = 0;     ///< 0 = off
  bool particles_csv = false;           ///< particles.csv at the end (input of insertions[].file)
  std::string directory;                ///< empty: the runner's default
};

struct DeckContact {
  std::string material_a, material_b;
  ContactModelSpec spec;
};

struct DeckSphere {
  Vec3 offset;        ///< m, from the clump's reference point
  double radius = 0;  ///< m
};

struct DeckTemplate {
  std::string name, material;
  double radius = 0;                ///< m, single sphere (0 for a clump)
  std::vector<DeckSphere> spheres;  ///< non-empty: a multi-sphere clump
  SizeDistribution size;
  bool is_clump() const { return !spheres.empty(); }
  /// Bounding radius of the nominal template (sphere radius or max |offset| + r), m.
  double bounding_radius() const;
  /// Smallest sphere radius of the nominal template, m.
  double smallest_radius() const;
};

struct DeckInsertion {
  std::string template_name;
  Region region;
  long count = 0;              ///< or
  double bulk_density = 0;     ///< kg/m^3 of the region (mass = bulk_density * volume), or
  double mass = 0;             ///< kg
  InsertionSpec::Placement placement = InsertionSpec::Placement::random;
  long attempts_per_particle = 1000;
  Vec3 velocity;               ///< m/s
  /// From a particle file (insertions[].file, e.g. a settled bed's
  /// particles.csv): the spheres as they are, in file order, instead of a
  /// region draw. Loaded and checked by parse_deck; SI units.
  std::string file;
  std::vector<Vec3> file_x, file_v, file_w;  ///< m, m/s, rad/s
  std::vector<double> file_radius;           ///< m
  bool from_file() const { return !file.empty(); }
};

struct DeckWall {
  enum class Kind { box, plane };
  Kind kind = Kind::plane;
  Vec3 lo, hi;           ///< box, m
  Vec3 point, normal;    ///< plane, m
  Vec3 velocity;         ///< plane translation, m/s
  std::string material;
};

/// Parallel bonds (contact/parallel_bond.hpp) formed once, right after
/// insertion, between the particles of the two materials whose surfaces are
/// closer than formation_gap_m.
struct DeckBond {
  std::string material_a, material_b;
  BondParams params;
  double formation_gap_m = 0;  ///< m; 0: touching (within round-off) only
};

/// A named set of triangles of a mesh file (0-based indices), for per-group wear.
struct DeckMeshGroup {
  std::string name;
  std::vector<int> triangles;
};

/// omega(t) = omega * min(1, t / ramp) for ramp > 0, else omega (rad/s).
double ramped_omega(double omega, double ramp_s, double t);

struct DeckMesh {
  std::string file;              ///< as resolved (relative to the deck's folder)
  std::string material;
  double unit_to_m = 1e-3;       ///< file units -> m
  bool allow_open = false;
  Vec3 offset;                   ///< m, added after unit conversion
  std::vector<Vec3> vertices;    ///< m, loaded and checked by parse_deck
  std::vector<std::array<int, 3>> triangles;
  bool rotates = false;
  Vec3 rotation_point, rotation_axis{0, 1, 0};  ///< m
  double omega_rad_s = 0;        ///< final rate, rad/s
  double ramp_s = 0;             ///< omega(t) = omega * min(1, t / ramp)
  Vec3 velocity;                 ///< m/s translation (superposed with rotation)
  bool track_loads = false;      ///< per-triangle loads and Archard wear (MeshWall::track_loads)
  double wear_constant = 0;      ///< Archard alpha_s, 1/Pa = m^2/N
  std::vector<DeckMeshGroup> groups;
  /// Neighbouring triangles with |n_a . n_b| >= this are coplanar (MeshWall;
  /// LIGGGHTS `curvature`, exported as acos in degrees when not the default).
  /// Not a YAML key: set by code that builds a Deck.
  double curvature_cos = 1.0 - 1e-5;
  /// omega(t), rad/s.
  double omega_at(double t) const;
};

struct Deck {
  std::string path;
  double duration_s = 0;
  std::uint64_t seed = 1;
  int threads = 1;
  DeckOutputs outputs;
  std::vector<std::string> warnings;

  Vec3 gravity{0, 0, -9.81};       ///< m/s^2
  double dt_s = 0;                 ///< resolved time step, s
  double rayleigh_time_s = 0;      ///< of the smallest particle, s
  double skin_m = 0;               ///< 0 = engine default
  int wall_slots = 6;              ///< simultaneous wall contacts per particle (SimulationConfig::wall_slots)
  std::vector<Material> materials; ///< index = material type id
  std::vector<DeckContact> contacts;
  std::vector<DeckTemplate> templates;
  std::vector<DeckInsertion> insertions;
  std::vector<DeckWall> walls;
  std::vector<DeckMesh> meshes;
  std::vector<DeckBond> bonds;

  int material_index(const std::string& name) const;
  const DeckTemplate& template_named(const std::string& name) const;
};

/// Reads and parses the file; InputError naming the file for a missing file.
Deck load_deck(const std::string& path);
/// Parses and validates; relative mesh paths are resolved against the folder
/// of name_for_messages. Throws InputError "name:line: key 'a.b': what".
Deck parse_deck(const std::string& yaml_text, const std::string& name_for_messages);
/// Creates the simulation: contact table, walls, moving meshes (with load
/// tracking and groups), the inserted particles (seeded: the same deck gives
/// the same particles) and then the bonds between touching particles.
std::unique_ptr<Simulation> build_simulation(const Deck& deck);
/// The key reference table (Markdown) from the registry.
std::string deck_keys_markdown();

}  // namespace biotill::dem
