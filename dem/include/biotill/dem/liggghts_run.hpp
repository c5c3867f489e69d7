#pragma once
// Runs a deck in LIGGGHTS 3.8 (docs/liggghts.md): exports the case
// (liggghts_export.hpp) into OUT/liggghts/, runs `liggghts -in in.deck`
// (np 1) or `mpirun -np N liggghts -in in.deck`, and reads its output back
// into OUT/timeseries.csv and OUT/summary.json with the bundled run's columns
// and fields (docs/dem.md "Run and checkpoints"), summary field
// "engine": "liggghts". Columns LIGGGHTS does not provide (contacts, plane
// forces) are left out and named in the CSV's header comment.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "biotill/dem/deck.hpp"

namespace biotill::dem {

struct LiggghtsRunOptions {
  int np = 1;                          ///< MPI processes (1: liggghts without mpirun)
  std::string liggghts = "liggghts";   ///< executable (PATH lookup)
  std::string mpirun = "mpirun";       ///< OpenMPI launcher
  std::vector<std::string> mesh_names; ///< as RunOptions::mesh_names
  bool particles_csv = false;          ///< OUT/particles.csv from LIGGGHTS' final state
  std::optional<std::array<Vec3, 2>> include_box;  ///< as LiggghtsExportOptions::include_box
};

struct LiggghtsRunSummary {
  long steps = 0;                  ///< steps LIGGGHTS ran
  long particles = 0;              ///< at the end (lost ones dropped)
  double wall_s = 0;               ///< whole process (start, mesh import, run, exit)
  double loop_s = 0;               ///< LIGGGHTS' own "Loop time" of its run commands
  double particle_steps_per_s = 0; ///< particles x steps / loop_s
  int timeseries_rows = 0;
  std::filesystem::path log;       ///< OUT/liggghts/log.liggghts
  std::vector<std::string> notes;  ///< deck settings the LIGGGHTS case does not carry
};

/// True when `exe` is an executable on PATH (or a path to one).
bool liggghts_available(const std::string& exe = "liggghts");

/// Throws InputError for a deck LIGGGHTS cannot reproduce (export) or an
/// ERROR LIGGGHTS reports before its run starts, NumericalError for one
/// during the run, IoError when it cannot be started or a file cannot be
/// written; the message quotes LIGGGHTS' own ERROR line and names the log.
LiggghtsRunSummary run_liggghts(const Deck& deck, const std::filesystem::path& out_dir,
                                const LiggghtsRunOptions& opt = {});

namespace detail {
/// The first "ERROR..." line of a LIGGGHTS log/screen text, "" if none.
std::string liggghts_error_line(const std::string& log_text);
}  // namespace detail

}  // namespace biotill::dem
