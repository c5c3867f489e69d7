// LIGGGHTS runner: export, run under mpirun, read back (liggghts_run.hpp).
// mpirun as root: OpenMPI refuses unless --allow-run-as-root or both
// OMPI_ALLOW_RUN_AS_ROOT and OMPI_ALLOW_RUN_AS_ROOT_CONFIRM are 1 (CI runs
// as root); both are given.
#include "biotill/dem/liggghts_run.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "biotill/common/atomic_write.hpp"
#include "biotill/common/error.hpp"
#include "biotill/dem/liggghts_export.hpp"
#include "biotill/dem/particle_csv.hpp"

namespace biotill::dem {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace detail {
std::string liggghts_error_line(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("ERROR", 0) == 0) return line;
  return "";
}
}  // namespace detail

namespace {

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs argv in `dir` with stdout and stderr into `screen`; the exit status
// (127: could not be started).
int spawn(const std::vector<std::string>& argv, const fs::path& dir, const fs::path& screen) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string dir_s = dir.string(), screen_s = screen.string();
  const pid_t pid = fork();
  if (pid < 0) throw IoError(fmt::format("cannot start '{}': fork failed: {}", argv[0], std::strerror(errno)));
  if (pid == 0) {  // child: only async-signal-safe calls until exec
    if (chdir(dir_s.c_str()) != 0) _exit(126);
    const int fd = open(screen_s.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) _exit(126);
    dup2(fd, 1);
    dup2(fd, 2);
    close(fd);
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, 0);
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    execvp(args[0], args.data());
    const char msg[] = "biotill: exec failed\n";
    (void)!write(2, msg, sizeof msg - 1);
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw IoError(fmt::format("waiting for '{}' failed: {}", argv[0], std::strerror(errno)));
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

struct LogFacts {
  double loop_s = 0;
  long steps = 0, atoms = -1, rebuilds = 0;
  bool run_started = false;
};

// "Loop time of 1.23 on 2 procs for 500 steps with 2000 atoms" per run.
LogFacts read_log(const std::string& text) {
  LogFacts f;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("Setting up run", 0) == 0) f.run_started = true;
    double t = 0;
    long procs = 0, steps = 0, atoms = 0;
    if (std::sscanf(line.c_str(), "Loop time of %lf on %ld procs for %ld steps with %ld atoms", &t, &procs, &steps,
                    &atoms) == 4) {
      f.loop_s += t;
      f.steps += steps;
      f.atoms = atoms;
    }
    long b = 0;
    if (std::sscanf(line.c_str(), "Neighbor list builds = %ld", &b) == 1) f.rebuilds += b;
  }
  return f;
}

std::vector<ParticleRow> read_final_dump(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw IoError("LIGGGHTS wrote no final dump " + file.string());
  std::string line;
  std::vector<std::string> cols;
  long n = -1, ln = 0;
  std::vector<ParticleRow> rows;
  while (std::getline(in, line)) {
    ++ln;
    if (line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
      std::getline(in, line);
      ++ln;
      n = std::atol(line.c_str());
    } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
      std::istringstream h(line.substr(11));
      std::string c;
      while (h >> c) cols.push_back(c);
      auto at = [&](const char* name) {
        for (std::size_t k = 0; k < cols.size(); ++k)
          if (cols[k] == name) return int(k);
        throw InputError(fmt::format("{}:{}: no column '{}'", file.string(), ln, name));
      };
      const int id = at("id"), ty = at("type"), x = at("x"), y = at("y"), z = at("z"), r = at("radius"), vx = at("vx"),
                vy = at("vy"), vz = at("vz"), wx = at("omegax"), wy = at("omegay"), wz = at("omegaz");
      std::vector<double> v(cols.size());
      for (long a = 0; a < n; ++a) {
        if (!std::getline(in, line)) throw InputError(fmt::format("{}: ends inside the atoms", file.string()));
        ++ln;
        std::istringstream rs(line);
        for (auto& q : v)
          if (!(rs >> q)) throw InputError(fmt::format("{}:{}: expected {} numbers", file.string(), ln, v.size()));
        rows.push_back({std::int64_t(v[id]) - 1, int(v[ty]) - 1, {v[x], v[y], v[z]}, {v[vx], v[vy], v[vz]},
                        {v[wx], v[wy], v[wz]}, v[r]});
      }
    }
  }
  if (n < 0) throw InputError(file.string() + ": no ATOMS section");
  return rows;
}

}  // namespace

bool liggghts_available(const std::string& exe) {
  if (exe.find('/') != std::string::npos) return access(exe.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::istringstream in(path);
  std::string dir;
  while (std::getline(in, dir, ':'))
    if (!dir.empty() && access((fs::path(dir) / exe).c_str(), X_OK) == 0) return true;
  return false;
}

LiggghtsRunSummary run_liggghts(const Deck& deck, const fs::path& out_dir, const LiggghtsRunOptions& opt) {
  if (opt.np < 1) throw InputError(fmt::format("LIGGGHTS run: np = {} must be >= 1", opt.np));
  const fs::path dir = fs::absolute(out_dir) / "liggghts";  // the child changes into it
  LiggghtsExportOptions eo;
  eo.mesh_names = opt.mesh_names;
  eo.final_dump = opt.particles_csv;
  eo.include_box = opt.include_box;
  eo.np = opt.np;
  const LiggghtsCase c = export_liggghts(deck, dir, eo);
  for (const char* f : {"series.txt", "log.liggghts", "screen.txt", "final.dump"}) {
    std::error_code ec;
    fs::remove(dir / f, ec);
  }
  for (const char* f : {"timeseries.csv", "summary.json", "particles.csv"}) {
    std::error_code ec;
    fs::remove(out_dir / f, ec);  // no stale output of an earlier run
  }

  std::vector<std::string> argv;
  if (opt.np > 1) {
    argv = {opt.mpirun};
    if (geteuid() == 0) argv.push_back("--allow-run-as-root");
    // OpenMPI counts cores as slots; more processes than cores need this.
    if (unsigned(opt.np) > std::max(1u, std::thread::hardware_concurrency())) argv.push_back("--oversubscribe");
    // A rank waiting for its neighbours yields its core instead of spinning:
    // on a machine shared with other work (or with concurrent study jobs)
    // a spinning rank took the core its neighbour needed, and np 2 ran 3-7x
    // slower than np 1 (docs/liggghts.md "MPI, root, installation").
    argv.insert(argv.end(), {"--mca", "mpi_yield_when_idle", "1"});
    argv.insert(argv.end(), {"-np", std::to_string(opt.np)});
  }
  argv.insert(argv.end(), {opt.liggghts, "-in", c.script, "-echo", "none", "-nocite", "-log", "log.liggghts"});
  const std::string launcher = argv.front();
  if (!liggghts_available(launcher))
    throw IoError(fmt::format("cannot run LIGGGHTS: '{}' is not on PATH (Debian: apt-get install liggghts "
                              "openmpi-bin)",
                              launcher));
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = spawn(argv, dir, dir / "screen.txt");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  LiggghtsRunSummary s;
  s.log = dir / "log.liggghts";
  s.notes = c.notes;
  const std::string log = slurp(s.log), screen = slurp(dir / "screen.txt");
  const LogFacts facts = read_log(log.empty() ? screen : log);
  std::string err = detail::liggghts_error_line(log);
  if (err.empty()) err = detail::liggghts_error_line(screen);
  auto write_failed = [&](const std::string& msg) {
    const json j = {{"engine", "liggghts"}, {"status", "failed"}, {"error", msg}, {"np", opt.np},
                    {"liggghts_log", s.log.string()}};
    write_file_atomic(out_dir / "summary.json", j.dump(2) + "\n");
  };
  if (rc != 0 || !err.empty() || facts.steps != c.total_steps) {
    const std::string cmd = fmt::format("{}", fmt::join(argv, " "));
    if ((rc == 126 || rc == 127) && err.empty()) {
      const std::string msg = fmt::format("cannot start '{}' (see {})", cmd, (dir / "screen.txt").string());
      write_failed(msg);
      throw IoError(msg);
    }
    const std::string msg =
        fmt::format("LIGGGHTS failed (exit status {}, {} of {} steps): {} (log: {}; command in {}: {})", rc,
                    facts.steps, c.total_steps, err.empty() ? "no ERROR line; see the log" : err, s.log.string(),
                    dir.string(), cmd);
    write_failed(msg);
    if (facts.run_started) throw NumericalError(msg);
    throw InputError(msg);
  }

  // Series rows: time step KE then F (3) and T (3) per mesh.
  std::vector<std::vector<double>> rows;
  if (c.series_every > 0) {
    std::ifstream in(dir / c.series);
    if (!in) throw IoError(fmt::format("LIGGGHTS wrote no {}", (dir / c.series).string()));
    std::string line;
    const std::size_t ncol = 3 + 6 * c.mesh_names.size();
    long ln = 0;
    while (std::getline(in, line)) {
      ++ln;
      if (line.empty() || line[0] == '#') continue;
      std::istringstream r(line);
      std::vector<double> v(ncol);
      for (auto& q : v)
        if (!(r >> q))
          throw InputError(fmt::format("{}:{}: expected {} numbers", (dir / c.series).string(), ln, ncol));
      if (long(std::llround(v[1])) == 0) continue;  // the bundled series starts after step 1
      rows.push_back(std::move(v));
    }
  }
  std::string csv = fmt::format(
      "# biotill dem time series from LIGGGHTS 3.8 (engine liggghts, {} processes; case in {}).\n"
      "# Forces and torques are those the particles exert on the wall (fix mesh/surface/stress);\n"
      "# mesh torque about the mesh's rotation point, *_Taxis_Nm = its component along the rotation axis.\n"
      "# Not available from LIGGGHTS (left out): contacts, plane*_F*_N (primitive walls report no force).\n",
      opt.np, dir.string());
  csv += "time_s,step,kinetic_energy_J";
  for (const auto& m : c.mesh_names)
    for (const char* q : {"Fx_N", "Fy_N", "Fz_N", "Tx_Nm", "Ty_Nm", "Tz_Nm", "Taxis_Nm"}) csv += "," + m + "_" + q;
  csv += "\n";
  for (const auto& v : rows) {
    csv += fmt::format("{:.12g},{},{:.12g}", v[0], std::llround(v[1]), v[2]);
    for (std::size_t m = 0; m < c.mesh_names.size(); ++m) {
      const double* q = &v[3 + 6 * m];
      const Vec3 a = c.mesh_axes[m];
      csv += fmt::format(",{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g}", q[0], q[1], q[2], q[3], q[4], q[5],
                         q[3] * a.x + q[4] * a.y + q[5] * a.z);
    }
    csv += "\n";
  }
  if (c.series_every > 0) write_file_atomic(out_dir / "timeseries.csv", csv);
  if (opt.particles_csv)
    write_particle_csv(out_dir / "particles.csv", read_final_dump(dir / c.final_dump),
                       fmt::format("particles at t = {:.12g} s (step {}) from LIGGGHTS 3.8; material = index in the "
                                   "deck's materials",
                                   double(c.total_steps) * c.dt_s, c.total_steps));

  s.steps = facts.steps;
  s.particles = facts.atoms;
  s.wall_s = wall;
  s.loop_s = facts.loop_s;
  s.particle_steps_per_s = facts.loop_s > 0 ? double(facts.atoms) * double(facts.steps) / facts.loop_s : 0.0;
  s.timeseries_rows = int(rows.size());
  const double ke = rows.empty() ? 0.0 : rows.back()[2];
  json j = {{"engine", "liggghts"},
            {"status", "completed"},
            {"error", ""},
            {"resumed", false},
            {"start_step", 0},
            {"step", s.steps},
            {"total_steps", c.total_steps},
            {"time_s", double(s.steps) * c.dt_s},
            {"end_time_s", double(c.total_steps) * c.dt_s},
            {"dt_s", c.dt_s},
            {"particles", s.particles},
            {"particles_start", c.particles},
            {"threads", 1},
            {"np", opt.np},
            {"neighbour_rebuilds", facts.rebuilds},
            {"kinetic_energy_J", rows.empty() ? json(nullptr) : json(ke)},
            {"wall_s", wall},
            {"loop_s", facts.loop_s},
            {"particle_steps_per_s", s.particle_steps_per_s},
            {"checkpoint", ""},
            {"checkpoints_written", 0},
            {"snapshots_written", 0},
            {"timeseries_rows", s.timeseries_rows},
            {"liggghts_log", s.log.string()},
            {"liggghts_pair_style", c.pair_style},
            {"notes", c.notes}};
  write_file_atomic(out_dir / "summary.json", j.dump(2) + "\n");
  return s;
}

}  // namespace biotill::dem
