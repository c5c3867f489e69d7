#pragma once
// Calibration parameters of a soil preset by name (seed 000 Table 3), mapped
// onto SoilPreset fields: soil materials (every non-tool material), soil-soil
// pairs (both non-tool) and soil-steel pairs (one is the tool material).
// Setting a pair parameter first makes every pair of that class an explicit
// law (copied from the law in force), so the other class is not touched.
#include <string>
#include <vector>

#include "biotill/studies/virtual_test.hpp"
#include "biotill/tillage/presets.hpp"

namespace biotill::studies {

struct SoilParameter {
  ParameterInfo info;  ///< baseline = the preset's value
  /// True when it changes the prepared bed (soil material and soil-soil laws:
  /// seed 000 §Results 1 explains the yield-strength effect by settling). The
  /// soil-steel laws touch only the bin walls while settling and are applied
  /// to the run on the shared bed.
  bool changes_bed = false;
};

/// Parameters of a preset: yield_strength, soil_density, soil_soil_friction,
/// soil_soil_rolling_friction, soil_soil_restitution, cohesion_energy_density,
/// soil_steel_friction, soil_steel_rolling_friction, soil_steel_restitution,
/// adhesion_energy_density (cohesion laws only where the preset has cohesion).
std::vector<SoilParameter> soil_parameters(const tillage::SoilPreset& p);

/// Sets one parameter; InputError naming it for an unknown name, a value
/// outside its bounds, or a cohesion value on a law without cohesion.
void apply_soil_parameter(tillage::SoilPreset& p, const std::string& name, double value);

}  // namespace biotill::studies
