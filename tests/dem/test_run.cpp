// The run driver: outputs, resume after a simulated kill gives the same
// timeseries.csv and final state as the uninterrupted run, divergence stops
// with a NumericalError and keeps the last checkpoint, progress reports.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bed.hpp"
#include "biotill/common/csv.hpp"
#include "biotill/common/error.hpp"
#include "biotill/dem/run.hpp"

using namespace dem_test;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("biotill_test_run_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
std::string g12(double v) {  // the timeseries number format
  char b[64];
  std::snprintf(b, sizeof b, "%.12g", v);
  return b;
}
RunOptions bed_options(const fs::path& dir, double dt) {
  RunOptions o;
  o.duration_s = 300 * dt;
  o.timeseries_interval_s = 10 * dt;
  o.vtk_interval_s = 100 * dt;
  o.checkpoint_interval_s = 100 * dt;
  o.out_dir = dir.string();
  return o;
}
}  // namespace

TEST(DemRun, ResumeAfterKillMatchesUninterruptedRun) {
  const fs::path da = fresh_dir("straight"), db = fresh_dir("killed");
  auto a = cohesive_bed(1);
  const RunSummary sa = run_simulation(*a, bed_options(da, a->dt()));
  EXPECT_TRUE(sa.completed);
  EXPECT_EQ(sa.end_step, 300);
  EXPECT_EQ(sa.timeseries_rows, 30);
  EXPECT_EQ(sa.checkpoints, 3);  // steps 100, 200, 300
  EXPECT_EQ(sa.snapshots, 4);    // steps 0, 100, 200, 300

  // "Kill" at step 130: 3 rows past the checkpoint at 100 are on disk.
  {
    auto b = cohesive_bed(1);
    RunOptions o = bed_options(db, b->dt());
    o.max_steps = 130;
    const RunSummary sb = run_simulation(*b, o);
    EXPECT_FALSE(sb.completed);
    EXPECT_EQ(sb.end_step, 130);
    EXPECT_EQ(biotill::read_numeric_csv(db / "timeseries.csv").rows.size(), 13u);
    EXPECT_EQ(nlohmann::json::parse(slurp(db / "checkpoint.json")).at("step").get<long>(), 100);
  }
  // Resume in a freshly built simulation (1 thread: test_state covers 2
  // threads; 2-thread barriers are slow on a loaded test machine).
  auto c = cohesive_bed(1);
  RunOptions o = bed_options(db, c->dt());
  o.resume = true;
  const RunSummary sc = run_simulation(*c, o);
  EXPECT_TRUE(sc.resumed);
  EXPECT_EQ(sc.start_step, 100);
  EXPECT_TRUE(sc.completed);
  EXPECT_EQ(state_difference(*a, *c), "");
  EXPECT_EQ(slurp(da / "timeseries.csv"), slurp(db / "timeseries.csv"));
  EXPECT_EQ(slurp(da / "particles.pvd"), slurp(db / "particles.pvd"));
  EXPECT_EQ(slurp(da / "mesh0.pvd"), slurp(db / "mesh0.pvd"));
  EXPECT_EQ(slurp(da / "particles_000003.vtp"), slurp(db / "particles_000003.vtp"));
  EXPECT_TRUE(fs::exists(db / "checkpoint_000000000300.bin"));
  EXPECT_FALSE(fs::exists(db / "checkpoint_000000000100.bin"));  // only the last one is kept
  const auto summary = nlohmann::json::parse(slurp(db / "summary.json"));
  EXPECT_EQ(summary.at("status"), "completed");
  EXPECT_EQ(summary.at("timeseries_rows"), 30);
  fs::remove_all(da);
  fs::remove_all(db);
}

// particle-steps/s is over the time loop (loop_s: steps and their in-loop
// outputs), as LIGGGHTS' "Loop time"; wall_s also holds the end-of-run
// checkpoint and particles.csv.
TEST(DemRun, RateIsOverTheTimeLoopWithoutTheEndOfRunFiles) {
  const fs::path d = fresh_dir("loop_time");
  auto a = cohesive_bed(1);
  RunOptions o = bed_options(d, a->dt());
  o.particles_csv = true;
  const RunSummary s = run_simulation(*a, o);
  ASSERT_TRUE(s.completed);
  EXPECT_GT(s.loop_s, 0.0);
  EXPECT_LT(s.loop_s, s.wall_s);
  const double n = double(a->particles().size());
  EXPECT_NEAR(s.particle_steps_per_s, n * 300 / s.loop_s, 1e-9 * s.particle_steps_per_s);
  const auto j = nlohmann::json::parse(slurp(d / "summary.json"));
  EXPECT_NEAR(j.at("loop_s").get<double>(), s.loop_s, 1e-12);
  EXPECT_NEAR(j.at("particle_steps_per_s").get<double>(), n * 300 / s.loop_s, 1e-9 * s.particle_steps_per_s);
  EXPECT_GE(j.at("wall_s").get<double>(), j.at("loop_s").get<double>());
  fs::remove_all(d);
}

TEST(DemRun, TimeseriesColumnsAndValues) {
  const fs::path d = fresh_dir("columns");
  auto sim = cohesive_bed(1, 4);
  RunOptions o = bed_options(d, sim->dt());
  o.duration_s = 40 * sim->dt();
  o.mesh_names = {"rotor"};
  run_simulation(*sim, o);
  const auto t = biotill::read_numeric_csv(d / "timeseries.csv");
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.columns.size(), 4u + 7u + 6u * 3u);  // time, step, KE, contacts; 7 per mesh; 3 per plane
  const auto& last = t.rows.back();
  EXPECT_EQ(last[t.column("step")], 40);
  EXPECT_NEAR(last[t.column("time_s")], 40 * sim->dt(), 1e-15);
  EXPECT_DOUBLE_EQ(last[t.column("kinetic_energy_J")], std::stod(g12(sim->kinetic_energy())));
  EXPECT_EQ(last[t.column("contacts")], double(sim->num_contacts()));
  const Vec3 f = sim->mesh(0).force(), tq = sim->mesh(0).torque_about_pivot();
  EXPECT_DOUBLE_EQ(last[t.column("rotor_Fz_N")], std::stod(g12(f.z)));
  EXPECT_LT(last[t.column("rotor_Fz_N")], 0.0);  // the bed pushes the floor down
  EXPECT_DOUBLE_EQ(last[t.column("rotor_Taxis_Nm")], last[t.column("rotor_Tz_Nm")]);  // axis = z
  EXPECT_DOUBLE_EQ(last[t.column("rotor_Tx_Nm")], std::stod(g12(tq.x)));
  EXPECT_DOUBLE_EQ(last[t.column("plane4_Fz_N")], std::stod(g12(sim->plane_force(4).z)));
  EXPECT_TRUE(fs::exists(d / "rotor_000000.vtp"));
  fs::remove_all(d);
}

namespace {
// 20 free spheres without gravity in a 1 m box domain; id 7 flies off
// upwards at 10 m/s and leaves z = 0.5505 m at step 551 (dt = 1e-4 s).
std::unique_ptr<Simulation> escape_set() {
  SimulationConfig c;
  c.dt = 1e-4;
  c.gravity = {0, 0, 0};
  auto sim = std::make_unique<Simulation>(table(ContactModelSpec{}), c);
  for (int k = 0; k < 20; ++k)
    sim->add_sphere({0.02 * (k % 5), 0.02 * (k / 5), 0}, 5e-3, 0, k == 7 ? Vec3{0, 0, 10} : Vec3{});
  return sim;
}
RunOptions escape_options(const fs::path& d) {
  RunOptions o;
  o.duration_s = 0.1;
  o.checkpoint_interval_s = 0.01;  // every 100 steps
  o.timeseries_interval_s = 0.001;
  o.out_dir = d.string();
  o.domain_lo = {-1, -1, -1};
  o.domain_hi = {1, 1, 0.5505};
  o.max_escaped_fraction = 0.01;  // 1 of 20 = 5 % is too many
  return o;
}
}  // namespace

TEST(DemRun, EscapingParticleIsNumericalErrorAndLastCheckpointKept) {
  const fs::path d = fresh_dir("escape");
  auto sim = escape_set();
  std::string msg;
  try {
    run_simulation(*sim, escape_options(d));
  } catch (const biotill::NumericalError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("step 551 "), std::string::npos) << msg;
  EXPECT_NE(msg.find("1 of 20 particles left the domain"), std::string::npos) << msg;
  EXPECT_NE(msg.find("lowest id 7"), std::string::npos) << msg;
  const auto ck = nlohmann::json::parse(slurp(d / "checkpoint.json"));
  EXPECT_EQ(ck.at("step").get<long>(), 500);
  EXPECT_EQ(nlohmann::json::parse(slurp(d / "summary.json")).at("status"), "diverged");
  // The kept checkpoint is good: it loads and holds particle 7 inside the box.
  auto again = escape_set();
  std::ifstream in(d / ck.at("file").get<std::string>(), std::ios::binary);
  again->load_state(in, "ck");
  EXPECT_EQ(again->steps_done(), 500);
  EXPECT_NEAR(again->particles().x[again->index_of(7)].z, 0.5, 1e-9);
  // A looser limit lets the same run finish.
  auto loose = escape_set();
  RunOptions o = escape_options(d);
  o.max_escaped_fraction = 0.05;
  EXPECT_TRUE(run_simulation(*loose, o).completed);
  fs::remove_all(d);
}

TEST(DemRun, NonFiniteVelocityIsNumericalErrorNamingTheParticle) {
  const fs::path d = fresh_dir("nan");
  auto sim = escape_set();
  sim->particles_mutable().v[sim->index_of(13)] = {0, std::nan(""), 0};
  try {
    run_simulation(*sim, escape_options(d));
    FAIL() << "no error";
  } catch (const biotill::NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("step 1 "), std::string::npos) << m;
    EXPECT_NE(m.find("particle id 13 has a non-finite"), std::string::npos) << m;
  }
  EXPECT_FALSE(fs::exists(d / "checkpoint.json"));  // nothing good to keep
  fs::remove_all(d);
}

TEST(DemRun, ProgressReportsEveryIntervalAndAtTheEnd) {
  const fs::path d = fresh_dir("progress");
  auto sim = escape_set();
  RunOptions o;
  o.duration_s = 0.005;  // 50 steps
  o.out_dir = d.string();
  std::vector<RunProgress> seen;
  o.progress = [&](const RunProgress& p) { seen.push_back(p); };
  o.progress_interval_s = 0;  // every step (the default 1 s would make the count depend on the machine)
  run_simulation(*sim, o);
  ASSERT_EQ(seen.size(), 51u);  // 50 steps + the final report
  EXPECT_EQ(seen.front().step, 1);
  EXPECT_EQ(seen.back().step, 50);
  EXPECT_EQ(seen.back().total_steps, 50);
  EXPECT_NEAR(seen.back().sim_time_s, 0.005, 1e-15);
  EXPECT_EQ(seen.back().eta_s, 0.0);
  EXPECT_GT(seen.back().particle_steps_per_s, 0.0);
  fs::remove_all(d);
}

TEST(DemRun, VtkSnapshotHoldsTheParticlesInIdOrder) {
  const fs::path d = fresh_dir("vtk");
  auto sim = escape_set();
  RunOptions o;
  o.duration_s = 0.002;
  o.vtk_interval_s = 0.001;
  o.out_dir = d.string();
  run_simulation(*sim, o);
  const std::string pvd = slurp(d / "particles.pvd");
  EXPECT_NE(pvd.find("file=\"particles_000002.vtp\""), std::string::npos);
  EXPECT_NE(pvd.find("timestep=\"0.001"), std::string::npos);
  const std::string v = slurp(d / "particles_000002.vtp");
  EXPECT_NE(v.find("NumberOfPoints=\"20\""), std::string::npos);
  // First appended array: radius_m, UInt64 byte count then doubles.
  const std::string mark = "<AppendedData encoding=\"raw\">\n_";
  const std::size_t at = v.find(mark) + mark.size();
  ASSERT_LT(at, v.size());
  std::uint64_t bytes;
  std::memcpy(&bytes, v.data() + at, 8);
  EXPECT_EQ(bytes, 20u * 8u);
  double r5;
  std::memcpy(&r5, v.data() + at + 8 + 5 * 8, 8);
  EXPECT_EQ(r5, 5e-3);
  fs::remove_all(d);
}

TEST(DemRun, ResumeErrors) {
  const fs::path d = fresh_dir("resume_err");
  auto sim = escape_set();
  RunOptions o;
  o.duration_s = 0.002;
  o.timeseries_interval_s = 0.001;
  o.out_dir = d.string();
  o.resume = true;
  try {
    run_simulation(*sim, o);
    FAIL() << "no error";
  } catch (const biotill::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint.json: no checkpoint to resume from"), std::string::npos);
  }
  o.resume = false;
  run_simulation(*sim, o);
  auto again = escape_set();
  o.resume = true;
  o.timeseries_interval_s = 0.0005;
  EXPECT_THROW(run_simulation(*again, o), biotill::InputError);  // other intervals
  // A truncated checkpoint binary: InputError naming it.
  o.timeseries_interval_s = 0.001;
  const std::string bin = nlohmann::json::parse(slurp(d / "checkpoint.json")).at("file");
  fs::resize_file(d / bin, fs::file_size(d / bin) - 10);
  try {
    run_simulation(*again, o);
    FAIL() << "no error";
  } catch (const biotill::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bin + ": checkpoint is truncated"), std::string::npos) << e.what();
  }
  o.timeseries_interval_s = -1;
  o.resume = false;
  EXPECT_THROW(run_simulation(*again, o), biotill::InputError);
  fs::remove_all(d);
}

TEST(DemRun, ProgressLine) {
  RunProgress p;
  p.step = 1200;
  p.total_steps = 50000;
  p.particle_steps_per_s = 4.12e6;
  p.eta_s = 133.4;
  EXPECT_EQ(progress_line(p), "step 1200/50000  4.1 M particle-steps/s  ETA 2 m 13 s");
  p.particle_steps_per_s = 950;
  p.eta_s = 7322;
  EXPECT_EQ(progress_line(p), "step 1200/50000  950 particle-steps/s  ETA 2 h 02 m");
  p.eta_s = 9.6;
  EXPECT_EQ(progress_line(p).substr(progress_line(p).size() - 8), "ETA 10 s");
}
