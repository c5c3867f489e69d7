#pragma once
// A deck as the equivalent LIGGGHTS 3.8 case (docs/liggghts.md): input
// script, read_data file with the very particles build_simulation inserts
// (so both engines start identical), the deck's meshes as ASCII STL in
// metres, and the motion as fix move/mesh. Contact laws map sub-model by
// sub-model (contact-models.md §1-§5); a law or feature LIGGGHTS 3.8 cannot
// reproduce is refused with an InputError naming it (and the material pair).
// SI units (LIGGGHTS `units si`).
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "biotill/dem/deck.hpp"

namespace biotill::dem {

struct LiggghtsExportOptions {
  /// Column and file stems of the meshes (default: mesh0, mesh1, ...), as
  /// RunOptions::mesh_names; mesh k is written as <name>.stl.
  std::vector<std::string> mesh_names;
  /// Also dump the final particles to final.dump (id type x y z radius v w).
  bool final_dump = false;
  /// A box (lo, hi, m) the domain must also hold: room for particles thrown
  /// beyond everything the deck places (LIGGGHTS drops a particle that leaves
  /// its box; the bundled engine has no box).
  std::optional<std::array<Vec3, 2>> include_box;
  /// MPI processes of the run: the script's `processors Px Py Pz` is the
  /// grid whose uniform sub-domains hold the most even particle counts
  /// (LIGGGHTS 3.8 has no `balance` command). 0: unknown, all processes
  /// along the particles' longest extent (`processors * 1 1` or similar).
  int np = 0;
};

/// The processor grid of export_liggghts for `np` processes: of the grids
/// Px Py Pz = np splitting the box [lo, hi] uniformly, the one whose fullest
/// sub-domain holds the fewest of the points `x`; ties go to the smaller cut
/// area (less ghost communication), then x before y before z.
std::array<int, 3> liggghts_processor_grid(const std::vector<Vec3>& x, Vec3 lo, Vec3 hi, int np);

/// What export_liggghts wrote and how to read its output back.
struct LiggghtsCase {
  std::filesystem::path dir;     ///< the case folder
  std::string script = "in.deck";        ///< input script (in dir)
  std::string data = "particles.data";   ///< read_data file (in dir)
  std::string series = "series.txt";     ///< fix print output written by the run (in dir)
  std::string final_dump;                ///< "final.dump" when asked for
  std::vector<std::string> mesh_files;   ///< <name>.stl per mesh (in dir)
  std::vector<std::string> mesh_names;
  std::vector<Vec3> mesh_axes;           ///< unit rotation axis (z without rotation), for *_Taxis_Nm
  long particles = 0;
  long total_steps = 0;                  ///< round(duration / dt), as the bundled run
  long series_every = 0;                 ///< steps between series rows (0: no series)
  double dt_s = 0;
  std::string pair_style;                ///< the "model ..." string of pair_style gran and wall/gran
  /// Deck settings the LIGGGHTS case does not carry (VTK, checkpoints, ...), one line each.
  std::vector<std::string> notes;
};

/// Throws InputError naming the first deck feature or contact law (with its
/// material pair) that LIGGGHTS 3.8 cannot reproduce identically; returns the
/// pair_style model string otherwise. Needs no files.
std::string liggghts_model(const Deck& deck);

/// Writes the case into dir (created; files replaced atomically). Throws
/// InputError as liggghts_model, IoError when a file cannot be written.
LiggghtsCase export_liggghts(const Deck& deck, const std::filesystem::path& dir,
                             const LiggghtsExportOptions& opt = {});

}  // namespace biotill::dem
