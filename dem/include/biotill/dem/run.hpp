#pragma once
// The run driver: advances a Simulation to an end time and writes into one
// output folder a time series (timeseries.csv), VTK snapshots (.vtp + .pvd
// collections), checkpoints (checkpoint_<step>.bin + checkpoint.json) and
// summary.json, and for meshes tracking loads <mesh>_triangles.csv
// (per-triangle wear and mean stresses, at the end of the call); resumes from the last checkpoint and stops with a
// NumericalError on divergence. File formats: docs/dem.md "Run and checkpoints".
#include <functional>
#include <string>
#include <vector>

#include "biotill/dem/simulation.hpp"

namespace biotill::dem {

struct RunProgress {
  long step = 0, total_steps = 0;   ///< steps done so far / step count at the end time
  double sim_time_s = 0;            ///< s
  double particle_steps_per_s = 0;  ///< particles x steps per wall second, in this call
  double eta_s = 0;                 ///< wall seconds to the end time at that rate
};

struct RunOptions {
  double duration_s = 0;             ///< s, end time: the run ends at the step nearest to it
  double timeseries_interval_s = 0;  ///< s between timeseries.csv rows (0: no rows)
  double vtk_interval_s = 0;         ///< s between VTK snapshots (0: none)
  double checkpoint_interval_s = 0;  ///< s between checkpoints (0: only the one at the end)
  std::string out_dir;               ///< created if absent
  /// Continue from out_dir's last checkpoint: the caller builds the simulation
  /// as for the first run (same deck), the driver loads the checkpoint into it.
  bool resume = false;
  std::function<void(const RunProgress&)> progress;  ///< about once per progress_interval_s and at the end
  double progress_interval_s = 1.0;                  ///< wall s
  long max_steps = -1;  ///< stop after this many steps of this call (-1: none); outputs stay resumable
  /// When a max_steps stop ends the call before the end time, write a
  /// checkpoint there (a planned pause); off, the stop behaves like a kill.
  bool checkpoint_on_stop = false;
  /// Domain box (m); unused unless lo < hi on every axis. More than
  /// max_escaped_fraction of the particles outside it is a divergence.
  Vec3 domain_lo, domain_hi;
  double max_escaped_fraction = 0.01;
  /// Write particles.csv (particle_csv.hpp) when the call returns (also after a --steps pause).
  bool particles_csv = false;
  std::vector<std::string> mesh_names;   ///< column/file prefixes; default mesh0, mesh1, ...
  std::vector<std::string> plane_names;  ///< default plane0, plane1, ...
};

struct RunSummary {
  long start_step = 0;    ///< step count when this call started (after a resume: the checkpoint's)
  long end_step = 0;      ///< step count when it returned
  long total_steps = 0;   ///< step count of the end time
  double end_time_s = 0;  ///< s
  double wall_s = 0;  ///< s, the whole call (resume, outputs at the end included)
  /// s, the time loop: the steps and the outputs due within them (rows,
  /// snapshots, interval checkpoints), without the end-of-run checkpoint and
  /// files (as LIGGGHTS' "Loop time" leaves out what follows its run).
  double loop_s = 0;
  double particle_steps_per_s = 0;  ///< particles x steps of this call / loop_s
  bool completed = false;  ///< reached the end time (false: stopped by max_steps)
  bool resumed = false;
  int checkpoints = 0, snapshots = 0, timeseries_rows = 0;  ///< written by this call
};

/// Runs `sim` to opt.duration_s writing the outputs into opt.out_dir (a fresh
/// run first removes the driver's own files there). Throws InputError for bad
/// options or a missing/mismatched checkpoint on resume, IoError when a file
/// cannot be written, NumericalError (step, time and particle id in the
/// message) when a position or velocity is not finite or too many particles
/// left the domain; the last checkpoint written before stays in place.
RunSummary run_simulation(Simulation& sim, const RunOptions& opt);

/// One progress line for a terminal, e.g.
/// "step 1200/50000  4.1 M particle-steps/s  ETA 2 m 13 s".
std::string progress_line(const RunProgress& p);

}  // namespace biotill::dem
