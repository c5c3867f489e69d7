#pragma once
// Physical extensions of a rotary-tillage simulation that a base deck may lack
// (the candidate causes of docs/diagnose.md). Each is off at its default, so
// a deck without them is the base model; each has one or two parameters:
//  - drivetrain idle torque T0 (N m): added to the shaft torque (and T0 |w|
//    to the power), the no-load torque of bearings, seals and gears;
//  - multi-blade interaction: the measured roller is simulated (its blades on
//    one shaft) instead of one blade whose torque is multiplied by the count;
//  - stones: a volume share of stones mixed into the soil (seed 002 §2.4),
//    radius 2x the soil particles, mineral density 2650 kg/m^3, no cohesion;
//  - soil-steel adhesion: extra adhesion energy density on the blade (J/m^3);
//  - plough pan: below a depth the soil is a bonded layer (parallel bonds,
//    seed 001's firm core layer): its Table 2 bond stiffness and strength
//    times a factor;
//  - strain-rate dependence of soil strength: cohesion and adhesion x
//    (1 + beta ln(v_tip / v_ref)), v_ref = 1 m/s (the chisel calibration
//    speed of seed 000, 0.94 m/s), the log-rate law of soil shear strength.
#include <string>
#include <vector>

#include "biotill/tillage/presets.hpp"
#include "biotill/tillage/soil_bin.hpp"

namespace biotill::studies {

struct ModelExtensions {
  double idle_torque_Nm = 0;        ///< N m, >= 0
  bool roller = false;              ///< simulate the measured blades on one shaft
  double stone_fraction = 0;        ///< volume share of stones in the soil solids, [0, 0.5]
  double extra_adhesion = 0;        ///< J/m^3 added to every soil-steel law, >= 0
  double pan_depth_mm = 0;          ///< top of the firmer layer below the surface, mm (0: no pan)
  double pan_stiffness = 0;         ///< pan bonds: seed 001 Table 2 stiffness and strength x this (0: no pan)
  double rate_beta = 0;             ///< strength gain per ln of tip speed, >= 0
  double rate_reference_speed = 1;  ///< m/s

  bool changes_bed() const { return stone_fraction > 0; }
  bool has_pan() const { return pan_depth_mm > 0 && pan_stiffness > 0; }
  bool any() const;
  /// Deck lines ("key: value") of the extensions that are on, for an extended deck.
  std::vector<std::string> deck_lines() const;
};

/// Deck keys of the extensions (idle-torque, roller, stone-fraction,
/// extra-adhesion, pan-depth, pan-stiffness, rate-beta); docs/diagnose.md.
const std::vector<std::string>& extension_keys();
/// Sets one extension from a deck key and its text value; InputError naming
/// the key, the value and the valid range.
void set_extension(ModelExtensions& ext, const std::string& key, const std::string& value);
/// InputError for any value out of range (names the key).
void validate(const ModelExtensions& ext);

/// The bed-changing extension (stones) applied to a soil preset; the bed is
/// bed_depth (m) deep: InputError for a pan at or below its floor.
void apply_bed_extensions(tillage::SoilPreset& p, const ModelExtensions& ext, double bed_depth);
/// The run-time extensions applied to a prepared bed: the plough pan (the
/// particles below its top become a bonded material; same packing), extra
/// adhesion and the strain-rate law at blade tip speed `tip_speed` (m/s).
void apply_run_extensions(tillage::SoilBed& bed, const ModelExtensions& ext, double tip_speed);
/// The strength factor of the strain-rate law at a tip speed (>= 0).
double rate_factor(const ModelExtensions& ext, double tip_speed);

}  // namespace biotill::studies
