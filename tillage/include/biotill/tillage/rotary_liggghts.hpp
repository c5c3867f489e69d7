#pragma once
// The rotary-tillage test (rotary.hpp) on LIGGGHTS 3.8 (docs/liggghts.md
// "Tillage on LIGGGHTS"): the run of run_rotary written as a DEM deck (the
// bed's particles, the bin planes, the blade in the same pose and motion,
// the same dt, step count and sampling), exported and run under mpirun by
// dem/liggghts_run.hpp, and read back into a RotaryResult that write_rotary
// turns into the same outputs. Metrics that need per-particle tracks (peak
// heights, sampled speeds) or the blade's Archard wear are left out and
// named in RotaryResult::engine_notes. SI units.
#include <filesystem>
#include <string>

#include "biotill/dem/deck.hpp"
#include "biotill/tillage/rotary.hpp"

namespace biotill::tillage {

/// run_rotary's set-up as a deck: materials and contact laws of the preset;
/// the bed particles as insertions[].file in bed order (engine id = bed
/// index; a soil material without particles gets an empty insertion, so the
/// laws of every soil material are checked); the floor and four side planes,
/// the front one at detail::rotary_front_wall_x; the blade (mesh "blade",
/// tool material, spec.mesh_curvature_cos) in the phase-0 pose rotating at
/// plan.omega about +y through the shaft and travelling at spec.speed; dt =
/// plan.dt, duration plan.steps dt, a row every spec.sample_every steps,
/// wall_slots and threads of the spec; bonds of bonded layers; particles.csv
/// at the end. `plan` = plan_rotary(bed, spec).
dem::Deck rotary_deck(const SoilBed& bed, const RotarySpec& spec, const RotaryResult& plan);

/// InputError naming the law (and material pair) or feature of the preset
/// that LIGGGHTS 3.8 cannot reproduce (dem::liggghts_model); needs no
/// particles (a planned_bed is enough).
void check_rotary_liggghts(const SoilBed& bed, const RotarySpec& spec);

struct RotaryLiggghtsOptions {
  int np = 1;                         ///< MPI processes (1: liggghts without mpirun)
  std::string liggghts = "liggghts";  ///< executable
  std::string mpirun = "mpirun";
};

/// Runs the test in LIGGGHTS with its engine files in out_dir/liggghts/
/// (dem-format timeseries.csv, summary.json, particles.csv, and the case in
/// out_dir/liggghts/liggghts/). The result has the series, the kinematics
/// and window of plan_rotary, the window means, x0 and x_final of every
/// particle (particle_tracks = false), no wear, engine "liggghts" and the
/// engine notes. Errors as dem::run_liggghts; InputError as check_rotary_liggghts.
RotaryResult run_rotary_liggghts(const SoilBed& bed, const RotarySpec& spec, const std::filesystem::path& out_dir,
                                 const RotaryLiggghtsOptions& opt = {});

}  // namespace biotill::tillage
