// run_simulation: the time loop with outputs, checkpoints, resume and
// divergence checks (formats in docs/dem.md "Run and checkpoints").
#include "biotill/dem/run.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "biotill/common/atomic_write.hpp"
#include "biotill/common/error.hpp"
#include "biotill/dem/particle_csv.hpp"
#include "biotill/dem/vtk.hpp"

namespace biotill::dem {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr const char* kFormat = "biotill-dem-checkpoint";
constexpr int kJsonVersion = 1;

long steps_of(double interval, double dt, const char* key) {
  if (!(interval >= 0) || !std::isfinite(interval))
    throw InputError(fmt::format("run option {} = {} must be a finite number >= 0 s", key, interval));
  if (interval == 0) return 0;
  return std::max(1L, long(std::llround(interval / dt)));
}

std::vector<std::string> names(const std::vector<std::string>& given, std::size_t n, const char* stem,
                               const char* key) {
  if (given.empty()) {
    std::vector<std::string> out;
    for (std::size_t k = 0; k < n; ++k) out.push_back(fmt::format("{}{}", stem, k));
    return out;
  }
  if (given.size() != n)
    throw InputError(fmt::format("run option {}: {} names for {} walls", key, given.size(), n));
  for (const auto& s : given) {
    bool ok = !s.empty() && s != "particles" && s != "timeseries" && s != "summary" && s != "checkpoint";
    for (char c : s) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
    if (!ok)
      throw InputError(fmt::format("run option {}: name '{}' must be letters, digits, '_' or '-' and not a "
                                   "reserved output name",
                                   key, s));
  }
  return given;
}

bool starts_with(const std::string& s, const std::string& p) { return s.compare(0, p.size(), p) == 0; }
bool ends_with(const std::string& s, const std::string& p) {
  return s.size() >= p.size() && s.compare(s.size() - p.size(), p.size(), p) == 0;
}

class Driver {
 public:
  Driver(Simulation& sim, const RunOptions& o) : sim_(sim), o_(o) {
    if (o.out_dir.empty()) throw InputError("run option out_dir is empty");
    if (!(o.duration_s > 0) || !std::isfinite(o.duration_s))
      throw InputError(fmt::format("run option duration_s = {} must be > 0 s", o.duration_s));
    if (!(o.max_escaped_fraction >= 0 && o.max_escaped_fraction <= 1))
      throw InputError(fmt::format("run option max_escaped_fraction = {} must be in [0, 1]", o.max_escaped_fraction));
    dir_ = o.out_dir;
    k_ts_ = steps_of(o.timeseries_interval_s, sim.dt(), "timeseries_interval_s");
    k_vtk_ = steps_of(o.vtk_interval_s, sim.dt(), "vtk_interval_s");
    k_ck_ = steps_of(o.checkpoint_interval_s, sim.dt(), "checkpoint_interval_s");
    total_ = std::max(1L, long(std::llround(o.duration_s / sim.dt())));
    mesh_names_ = names(o.mesh_names, sim.num_meshes(), "mesh", "mesh_names");
    plane_names_ = names(o.plane_names, sim.num_planes(), "plane", "plane_names");
    box_ = o.domain_lo.x < o.domain_hi.x && o.domain_lo.y < o.domain_hi.y && o.domain_lo.z < o.domain_hi.z;
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (ec) throw IoError(fmt::format("cannot create output directory '{}': {}", dir_.string(), ec.message()));
  }

  RunSummary run() {
    RunSummary s;
    s.resumed = o_.resume;
    if (o_.resume) resume(); else fresh_start();
    s.start_step = sim_.steps_done();
    s.total_steps = total_;
    if (k_ts_ > 0) {
      ts_.open(dir_ / "timeseries.csv", std::ios::binary | std::ios::app);
      if (!ts_) throw IoError(fmt::format("cannot open '{}' for appending", (dir_ / "timeseries.csv").string()));
    }
    const auto t0 = std::chrono::steady_clock::now();
    auto last_report = t0;
    loop_end_ = t0;
    bool loop_timed = false;
    const double n = double(sim_.particles().size());
    auto rate = [&](std::chrono::steady_clock::time_point now) {
      const double wall = std::chrono::duration<double>(now - t0).count();
      return wall > 0 ? n * double(sim_.steps_done() - s.start_step) / wall : 0.0;
    };
    auto report = [&](std::chrono::steady_clock::time_point now) {
      if (!o_.progress) return;
      RunProgress p;
      p.step = sim_.steps_done();
      p.total_steps = total_;
      p.sim_time_s = sim_.time();
      p.particle_steps_per_s = rate(now);
      const long left = std::max(0L, total_ - p.step);
      p.eta_s = p.particle_steps_per_s > 0 ? n * double(left) / p.particle_steps_per_s : 0.0;
      o_.progress(p);
    };

    try {
      long done_here = 0;
      while (sim_.steps_done() < total_ && (o_.max_steps < 0 || done_here < o_.max_steps)) {
        try {
          sim_.step();
        } catch (const NumericalError& e) {
          throw NumericalError(fmt::format("step {} (t = {:.9g} s): {}", sim_.steps_done() + 1, sim_.time(), e.what()));
        }
        ++done_here;
        check_health();
        const long st = sim_.steps_done();
        const bool last = st == total_;
        if (k_ts_ > 0 && (st % k_ts_ == 0 || last)) {
          write_row();
          ++rows_;
        }
        if (k_vtk_ > 0 && (st % k_vtk_ == 0 || last)) snapshot();
        if (last) {  // the time loop ends here: the end-of-run checkpoint is not part of it
          loop_end_ = std::chrono::steady_clock::now();
          loop_timed = true;
        }
        if ((k_ck_ > 0 && st % k_ck_ == 0) || last) checkpoint();
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - last_report).count() >= o_.progress_interval_s) {
          report(now);
          last_report = now;
        }
      }
    } catch (const NumericalError& e) {
      try {  // best effort: the NumericalError is what the caller must see
        if (ts_.is_open()) ts_.flush();
        loop_end_ = std::chrono::steady_clock::now();
        write_summary(s, "diverged", e.what(), t0);
      } catch (const std::exception&) {
      }
      throw;
    }
    if (!loop_timed) loop_end_ = std::chrono::steady_clock::now();
    if (ts_.is_open()) {
      ts_.flush();
      if (!ts_) throw IoError(fmt::format("writing '{}' failed (disk full?)", (dir_ / "timeseries.csv").string()));
    }
    if (o_.checkpoint_on_stop && sim_.steps_done() < total_ &&
        !(k_ck_ > 0 && sim_.steps_done() % k_ck_ == 0))
      checkpoint();
    const auto now = std::chrono::steady_clock::now();
    report(now);
    s.end_step = sim_.steps_done();
    s.completed = s.end_step >= total_;
    s.end_time_s = sim_.time();
    s.wall_s = std::chrono::duration<double>(now - t0).count();
    s.loop_s = std::chrono::duration<double>(loop_end_ - t0).count();
    s.particle_steps_per_s = rate(loop_end_);
    s.checkpoints = checkpoints_;
    s.snapshots = snapshots_written_;
    s.timeseries_rows = rows_;
    write_triangle_tables();
    if (o_.particles_csv)
      write_particle_csv(dir_ / "particles.csv", particle_rows(sim_),
                         fmt::format("biotill dem particles at t = {:.12g} s (step {}); material = index in the "
                                     "deck's materials",
                                     sim_.time(), sim_.steps_done()));
    write_summary(s, s.completed ? "completed" : "stopped", "", t0);
    return s;
  }

 private:
  // ---- start -------------------------------------------------------------
  void fresh_start() {
    // Remove only the driver's own files so that no stale snapshot or
    // checkpoint of an earlier run is mistaken for this one's.
    std::vector<std::string> stems = {"particles"};
    stems.insert(stems.end(), mesh_names_.begin(), mesh_names_.end());
    std::vector<fs::path> old;
    for (const auto& e : fs::directory_iterator(dir_)) {
      const std::string f = e.path().filename().string();
      bool ours = f == "timeseries.csv" || f == "summary.json" || f == "checkpoint.json" || f == "particles.csv" ||
                  (starts_with(f, "checkpoint_") && ends_with(f, ".bin"));
      for (const auto& m : mesh_names_) ours = ours || f == m + "_triangles.csv";
      for (const auto& st : stems)
        ours = ours || f == st + ".pvd" || (starts_with(f, st + "_") && ends_with(f, ".vtp"));
      if (ours && e.is_regular_file()) old.push_back(e.path());
    }
    for (const auto& f : old) {
      std::error_code ec;
      fs::remove(f, ec);
      if (ec) throw IoError(fmt::format("cannot remove the old output '{}': {}", f.string(), ec.message()));
    }
    if (k_ts_ > 0) {
      std::ofstream out(dir_ / "timeseries.csv", std::ios::binary | std::ios::trunc);
      out << "# biotill dem time series. Forces and torques are those the particles exert on the wall;\n"
             "# mesh torque about the mesh's rotation point, *_Taxis_Nm = its component along the rotation axis.\n";
      bool loads = false;
      for (int m = 0; m < int(sim_.num_meshes()); ++m) loads = loads || sim_.mesh(m).tracks_loads();
      if (loads)
        out << "# *_wear_m3: Archard wear volume since t = 0 (mesh or triangle group); *_mean_normal_stress_Pa: the "
               "mesh's total normal force / its area.\n";
      if (!sim_.bonds().empty()) out << "# bonds_intact, bonds_broken: parallel bonds (counts).\n";
      out << header() << "\n";
      if (!out) throw IoError(fmt::format("cannot write '{}'", (dir_ / "timeseries.csv").string()));
    }
    if (k_vtk_ > 0 && sim_.steps_done() % k_vtk_ == 0) snapshot();
  }

  void resume() {
    const fs::path jp = dir_ / "checkpoint.json";
    std::ifstream jin(jp);
    if (!jin) throw InputError(fmt::format("{}: no checkpoint to resume from", jp.string()));
    json j;
    try {
      jin >> j;
      if (j.at("format").get<std::string>() != kFormat || j.at("version").get<int>() != kJsonVersion)
        throw InputError(fmt::format("{}: not a version {} {} file", jp.string(), kJsonVersion, kFormat));
      const auto& k = j.at("intervals_steps");
      if (k.at("timeseries").get<long>() != k_ts_ || k.at("vtk").get<long>() != k_vtk_ ||
          k.at("checkpoint").get<long>() != k_ck_)
        throw InputError(fmt::format(
            "{}: the checkpointed run used output intervals (timeseries, vtk, checkpoint) of ({}, {}, {}) steps, "
            "this one ({}, {}, {}); resume with the same intervals",
            jp.string(), k.at("timeseries").get<long>(), k.at("vtk").get<long>(), k.at("checkpoint").get<long>(),
            k_ts_, k_vtk_, k_ck_));
      ck_file_ = j.at("file").get<std::string>();
      if (ck_file_.empty() || ck_file_.find_first_of("/\\") != std::string::npos)
        throw InputError(fmt::format("{}: 'file' must be a file name in the same directory", jp.string()));
      rows_before_ = j.at("timeseries_rows").get<long>();
      ts_bytes_ = j.at("timeseries_bytes").get<std::uintmax_t>();
      for (const auto& e : j.at("snapshots")) snaps_.push_back({e.at("step").get<long>(), e.at("time_s").get<double>()});
    } catch (const json::exception& e) {
      throw InputError(fmt::format("{}: {}", jp.string(), e.what()));
    }
    const fs::path bp = dir_ / ck_file_;
    std::ifstream bin(bp, std::ios::binary);
    if (!bin) throw InputError(fmt::format("{}: checkpoint file named in {} is missing", bp.string(), jp.string()));
    sim_.load_state(bin, bp.string());
    if (sim_.steps_done() != j.at("step").get<long>())
      throw InputError(fmt::format("{}: holds step {}, {} says {}", bp.string(), sim_.steps_done(), jp.string(),
                                   j.at("step").get<long>()));
    if (k_ts_ > 0) {  // drop the rows written after the checkpoint
      const fs::path tp = dir_ / "timeseries.csv";
      std::error_code ec;
      const auto size = fs::file_size(tp, ec);
      if (ec || size < ts_bytes_)
        throw InputError(fmt::format("{}: shorter than at the checkpoint ({} bytes); cannot resume", tp.string(),
                                     ts_bytes_));
      fs::resize_file(tp, ts_bytes_, ec);
      if (ec) throw IoError(fmt::format("cannot truncate '{}': {}", tp.string(), ec.message()));
    }
  }

  // ---- outputs -----------------------------------------------------------
  std::string header() const {
    std::string h = "time_s,step,kinetic_energy_J,contacts";
    for (const auto& m : mesh_names_)
      for (const char* c : {"Fx_N", "Fy_N", "Fz_N", "Tx_Nm", "Ty_Nm", "Tz_Nm", "Taxis_Nm"}) h += "," + m + "_" + c;
    for (const auto& p : plane_names_)
      for (const char* c : {"Fx_N", "Fy_N", "Fz_N"}) h += "," + p + "_" + c;
    for (int m = 0; m < int(sim_.num_meshes()); ++m) {
      if (!sim_.mesh(m).tracks_loads()) continue;
      h += "," + mesh_names_[m] + "_wear_m3," + mesh_names_[m] + "_mean_normal_stress_Pa";
      for (const auto& g : sim_.mesh(m).loads().group_names()) h += "," + mesh_names_[m] + "_" + g + "_wear_m3";
    }
    if (!sim_.bonds().empty()) h += ",bonds_intact,bonds_broken";
    return h;
  }

  void write_row() {
    std::string r = fmt::format("{:.12g},{},{:.12g},{}", sim_.time(), sim_.steps_done(), sim_.kinetic_energy(),
                                sim_.num_contacts());
    for (int m = 0; m < int(sim_.num_meshes()); ++m) {
      const MeshWall& mw = sim_.mesh(m);
      const Vec3 f = mw.force(), t = mw.torque_about_pivot();
      r += fmt::format(",{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g}", f.x, f.y, f.z, t.x, t.y, t.z,
                       dot(t, mw.axis()));
    }
    for (int k = 0; k < int(sim_.num_planes()); ++k) {
      const Vec3 f = sim_.plane_force(k);
      r += fmt::format(",{:.12g},{:.12g},{:.12g}", f.x, f.y, f.z);
    }
    for (int m = 0; m < int(sim_.num_meshes()); ++m) {
      const MeshWall& mw = sim_.mesh(m);
      if (!mw.tracks_loads()) continue;
      // Sums in triangle order; the mean normal stress is area-weighted
      // (total normal force / total area) at this step.
      const MeshLoads& L = mw.loads();
      double wear = 0, fn = 0, area = 0;
      for (int t = 0; t < int(L.size()); ++t) {
        wear += L.wear_volume(t);
        fn += L.normal_force(t);
        area += L.area(t);
      }
      r += fmt::format(",{:.12g},{:.12g}", wear, fn / area);
      for (const auto& g : L.group_names()) r += fmt::format(",{:.12g}", L.group(g).wear_volume);
    }
    if (!sim_.bonds().empty()) {
      const std::size_t broken = sim_.num_broken_bonds();
      r += fmt::format(",{},{}", sim_.bonds().size() - broken, broken);
    }
    r += "\n";
    ts_.write(r.data(), std::streamsize(r.size()));
  }

  // <mesh>_triangles.csv per mesh tracking loads: the per-triangle wear and
  // time-mean stresses since t = 0 (rewritten whole, atomically).
  void write_triangle_tables() const {
    for (int m = 0; m < int(sim_.num_meshes()); ++m) {
      const MeshWall& mw = sim_.mesh(m);
      if (!mw.tracks_loads()) continue;
      const MeshLoads& L = mw.loads();
      std::string out = fmt::format(
          "# biotill dem per-triangle loads of mesh '{}' at t = {:.12g} s (step {}); triangle = 0-based index in "
          "the mesh file;\n# Archard wear constant {:.6g} 1/Pa; mean stresses are time means over {:.12g} s.\n",
          mesh_names_[m], sim_.time(), sim_.steps_done(), L.wear_constant(), L.interval());
      out += "triangle,area_m2,wear_volume_m3,wear_depth_m,mean_normal_stress_Pa,mean_shear_stress_Pa\n";
      for (int t = 0; t < int(L.size()); ++t)
        out += fmt::format("{},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g}\n", t, L.area(t), L.wear_volume(t),
                           L.wear_depth(t), L.mean_normal_stress(t), L.mean_shear_stress(t));
      write_file_atomic(dir_ / (mesh_names_[m] + "_triangles.csv"), out);
    }
  }

  static std::string snap_name(const std::string& stem, std::size_t index) {
    return fmt::format("{}_{:06d}.vtp", stem, index);
  }

  void snapshot() {
    const std::size_t idx = snaps_.size();
    write_particles_vtp(dir_ / snap_name("particles", idx), sim_);
    for (int m = 0; m < int(sim_.num_meshes()); ++m)
      write_mesh_vtp(dir_ / snap_name(mesh_names_[m], idx), sim_.mesh(m));
    snaps_.push_back({sim_.steps_done(), sim_.time()});
    auto pvd = [&](const std::string& stem) {
      std::vector<PvdEntry> e;
      for (std::size_t k = 0; k < snaps_.size(); ++k) e.push_back({snaps_[k].time_s, snap_name(stem, k)});
      write_pvd(dir_ / (stem + ".pvd"), e);
    };
    pvd("particles");
    for (const auto& m : mesh_names_) pvd(m);
    ++snapshots_written_;
  }

  void checkpoint() {
    std::uintmax_t ts_bytes = 0;
    if (ts_.is_open()) {
      ts_.flush();
      if (!ts_) throw IoError(fmt::format("writing '{}' failed (disk full?)", (dir_ / "timeseries.csv").string()));
      ts_bytes = fs::file_size(dir_ / "timeseries.csv");
    }
    // New binary under its own name first, then the json that points at it
    // (the commit), then the old binary: a crash at any moment leaves a
    // consistent json + binary pair.
    const std::string file = fmt::format("checkpoint_{:012d}.bin", sim_.steps_done());
    write_via_temp(dir_ / file, [&](const fs::path& tmp) {
      std::ofstream out(tmp, std::ios::binary);
      if (!out) throw IoError(fmt::format("cannot open '{}' for writing", tmp.string()));
      sim_.save_state(out);
      out.close();
      if (!out) throw IoError(fmt::format("writing '{}' failed (disk full?)", (dir_ / file).string()));
    });
    json snaps = json::array();
    for (const auto& s : snaps_) snaps.push_back({{"step", s.step}, {"time_s", s.time_s}});
    const json j = {{"format", kFormat},
                    {"version", kJsonVersion},
                    {"file", file},
                    {"step", sim_.steps_done()},
                    {"time_s", sim_.time()},
                    {"dt_s", sim_.dt()},
                    {"particles", sim_.particles().size()},
                    {"intervals_steps", {{"timeseries", k_ts_}, {"vtk", k_vtk_}, {"checkpoint", k_ck_}}},
                    {"timeseries_bytes", ts_bytes},
                    {"timeseries_rows", rows_before_ + rows_},
                    {"snapshots", snaps}};
    write_file_atomic(dir_ / "checkpoint.json", j.dump(2) + "\n");
    if (!ck_file_.empty() && ck_file_ != file) {
      std::error_code ec;
      fs::remove(dir_ / ck_file_, ec);  // a leftover old binary is harmless
    }
    ck_file_ = file;
    ++checkpoints_;
  }

  void write_summary(const RunSummary& s, const char* status, const std::string& error,
                     std::chrono::steady_clock::time_point t0) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double loop = std::chrono::duration<double>(loop_end_ - t0).count();
    const double n = double(sim_.particles().size());
    json j = {{"engine", "bundled"},
              {"status", status},
              {"error", error},
              {"resumed", s.resumed},
              {"start_step", s.start_step},
              {"step", sim_.steps_done()},
              {"total_steps", total_},
              {"time_s", sim_.time()},
              {"end_time_s", double(total_) * sim_.dt()},
              {"dt_s", sim_.dt()},
              {"particles", sim_.particles().size()},
              {"threads", sim_.threads()},
              {"neighbour_rebuilds", sim_.num_rebuilds()},
              {"kinetic_energy_J", sim_.kinetic_energy()},
              {"wall_s", wall},
              {"loop_s", loop},
              {"particle_steps_per_s", loop > 0 ? n * double(sim_.steps_done() - s.start_step) / loop : 0.0},
              {"checkpoint", ck_file_},
              {"checkpoints_written", checkpoints_},
              {"snapshots_written", snapshots_written_},
              {"timeseries_rows", rows_before_ + rows_}};
    if (!std::isfinite(j["kinetic_energy_J"].get<double>())) j["kinetic_energy_J"] = nullptr;
    write_file_atomic(dir_ / "summary.json", j.dump(2) + "\n");
  }

  // ---- divergence ----------------------------------------------------------
  void check_health() const {
    const Particles& p = sim_.particles();
    const int n = int(p.size());
    std::int64_t bad = INT64_MAX, first_out = INT64_MAX;
    long out = 0;
    const Vec3 lo = o_.domain_lo, hi = o_.domain_hi;
    const bool box = box_;
    // min and integer + reductions are exact: the verdict is thread-count independent.
#pragma omp parallel for schedule(static) num_threads(sim_.threads()) reduction(min : bad, first_out) reduction(+ : out)
    for (int i = 0; i < n; ++i) {
      const Vec3 x = p.x[i], v = p.v[i];
      if (!(std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z) && std::isfinite(v.x) &&
            std::isfinite(v.y) && std::isfinite(v.z)))
        bad = std::min(bad, p.id[i]);
      if (box && !(x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z && x.z <= hi.z)) {
        ++out;
        first_out = std::min(first_out, p.id[i]);
      }
    }
    auto vec = [](Vec3 a) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", a.x, a.y, a.z); };
    if (bad != INT64_MAX) {
      const int i = sim_.index_of(bad);
      throw NumericalError(fmt::format(
          "step {} (t = {:.9g} s): particle id {} has a non-finite position {} m or velocity {} m/s "
          "(time step too large or contact parameters unstable?)",
          sim_.steps_done(), sim_.time(), bad, vec(p.x[i]), vec(p.v[i])));
    }
    if (box && double(out) > o_.max_escaped_fraction * n) {
      const int i = sim_.index_of(first_out);
      throw NumericalError(fmt::format(
          "step {} (t = {:.9g} s): {} of {} particles left the domain {} .. {} m (limit {:.3g} %); lowest id {} at {} m",
          sim_.steps_done(), sim_.time(), out, n, vec(lo), vec(hi), 100 * o_.max_escaped_fraction, first_out,
          vec(p.x[i])));
    }
  }

  struct Snap {
    long step;
    double time_s;
  };
  Simulation& sim_;
  const RunOptions& o_;
  fs::path dir_;
  long k_ts_ = 0, k_vtk_ = 0, k_ck_ = 0, total_ = 0;
  std::vector<std::string> mesh_names_, plane_names_;
  bool box_ = false;
  std::ofstream ts_;
  std::vector<Snap> snaps_;
  std::string ck_file_;
  std::chrono::steady_clock::time_point loop_end_;  // end of the time loop (RunSummary::loop_s)
  std::uintmax_t ts_bytes_ = 0;
  long rows_before_ = 0;
  int rows_ = 0, checkpoints_ = 0, snapshots_written_ = 0;
};

}  // namespace

RunSummary run_simulation(Simulation& sim, const RunOptions& opt) { return Driver(sim, opt).run(); }

std::string progress_line(const RunProgress& p) {
  const double r = p.particle_steps_per_s;
  const std::string rate = r >= 1e9   ? fmt::format("{:.1f} G ", r / 1e9)
                           : r >= 1e6 ? fmt::format("{:.1f} M ", r / 1e6)
                           : r >= 1e3 ? fmt::format("{:.1f} k ", r / 1e3)
                                      : fmt::format("{:.0f} ", r);
  const long e = std::lround(std::max(0.0, p.eta_s));
  const std::string eta = e >= 3600 ? fmt::format("{} h {:02d} m", e / 3600, (e % 3600) / 60)
                          : e >= 60 ? fmt::format("{} m {} s", e / 60, e % 60)
                                    : fmt::format("{} s", e);
  return fmt::format("step {}/{}  {}particle-steps/s  ETA {}", p.step, p.total_steps, rate, eta);
}

}  // namespace biotill::dem
