#pragma once
// Soil presets: the DEM soils of the seed papers (docs/tillage.md has the
// provenance of every number). SI units. A preset is plain data: materials,
// contact laws per material pair, particle sizes, layers and the bin the paper
// used; `Scale::quick` enlarges the particles and shrinks the bin for previews
// and tests, `Scale::paper` is the paper's set-up.
#include <optional>
#include <string>
#include <vector>

#include "biotill/dem/contact/parallel_bond.hpp"
#include "biotill/dem/contact_table.hpp"
#include "biotill/dem/materials.hpp"
#include "biotill/dem/size_distribution.hpp"

namespace biotill::tillage {

enum class Scale { quick, paper };
/// "quick" / "paper"; InputError naming the value otherwise.
Scale scale_from_name(const std::string& name);
std::string scale_name(Scale s);

/// Contact law of one material pair (indices into SoilPreset::materials).
struct PairLaw {
  int a = 0, b = 0;
  dem::ContactModelSpec spec;
};

/// A horizontal soil layer between two depths below the surface, m.
struct SoilLayer {
  std::string name;
  double top = 0, bottom = 0;  ///< depth below the surface, m (top < bottom)
  int material = 0;            ///< index into SoilPreset::materials
  bool bonded = false;         ///< parallel bonds between touching particles of this layer
};

/// Extra particles mixed into a layer (stones of seed 002).
struct Inclusion {
  std::string name;
  int material = 0;
  std::string layer;            ///< layer name they are mixed into
  double count_fraction = 0;    ///< share of that layer's particles
  double nominal_radius = 0;    ///< m
  dem::SizeDistribution size;
};

struct BinSize {
  double length = 0, width = 0;  ///< m (x travel, y across)
  double depth = 0;              ///< m working depth after trimming (surface height above the floor)
};

struct SoilPreset {
  std::string name;        ///< e.g. "yrd-loam"
  std::string title;       ///< one line
  std::string provenance;  ///< seed paper and tables
  Scale scale = Scale::quick;
  std::vector<dem::Material> materials;  ///< soil materials first, the tool (steel) last
  int tool_material = 0;
  dem::ContactModelSpec default_law;     ///< pairs not listed in `laws`
  std::vector<PairLaw> laws;
  double nominal_radius = 0;             ///< m, r = factor * nominal_radius
  dem::SizeDistribution size;
  std::vector<SoilLayer> layers;         ///< from the surface down; the last reaches the floor
  std::vector<Inclusion> inclusions;
  std::optional<dem::BondParams> bond;   ///< for bonded layers
  double bulk_density = 0;               ///< kg/m^3 target of the bed (0: paper gives none)
  BinSize bin;                           ///< the paper's bin (paper) or the preview bin (quick)
  double paper_particle_count = 0;       ///< as reported (0: not reported)
  std::vector<std::string> notes;        ///< assumptions and deviations from the paper
};

/// Names of the presets, in a fixed order.
std::vector<std::string> soil_preset_names();
/// The preset at a scale; InputError listing the valid names for an unknown one.
SoilPreset soil_preset(const std::string& name, Scale scale = Scale::quick);

/// Builds the engine's contact table of a preset (default law + per-pair laws).
dem::ContactTable contact_table(const SoilPreset& p);

}  // namespace biotill::tillage
