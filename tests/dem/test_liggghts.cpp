// LIGGGHTS 3.8 export and runner (docs/liggghts.md): the script carries the
// deck's laws, units and meshes in metres; unmappable laws are refused by
// name; a LIGGGHTS ERROR is reported with its own line; and a paddle turning
// through a settled cohesive bed gives the same torque, force and kinetic
// energy in both engines. The runs need `liggghts` on PATH (CI installs
// it: scripts/install-deps.sh) and skip only without it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "biotill/common/csv.hpp"
#include "biotill/common/error.hpp"
#include "biotill/dem/deck.hpp"
#include "biotill/dem/liggghts_export.hpp"
#include "biotill/dem/liggghts_run.hpp"
#include "biotill/dem/run.hpp"

namespace fs = std::filesystem;
using namespace biotill;
using namespace biotill::dem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("biotill_liggghts_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

// A 60 x 6 x 60 mm steel paddle (mm), pointing +x from the shaft (y axis)
// 60 .. 120 mm out, at shaft height: it turns down into the bed.
void write_paddle(const fs::path& p) {
  const double v[8][3] = {{-30, -3, -120}, {30, -3, -120}, {30, 3, -120}, {-30, 3, -120},
                          {-30, -3, -60},  {30, -3, -60},  {30, 3, -60},  {-30, 3, -60}};
  const int f[12][3] = {{1, 4, 3}, {1, 3, 2}, {5, 6, 7}, {5, 7, 8}, {1, 2, 6}, {1, 6, 5},
                        {4, 8, 7}, {4, 7, 3}, {1, 5, 8}, {1, 8, 4}, {2, 3, 7}, {2, 7, 6}};
  std::ofstream o(p);
  for (const auto& q : v) o << "v " << -q[2] << " " << q[1] << " " << q[0] << "\n";  // -z -> +x, proper rotation
  for (const auto& t : f) o << "f " << t[0] << " " << t[1] << " " << t[2] << "\n";
}

// Issue 8's soil and steel: Hertz-Mindlin, SJKR cohesion, EPSD2 rolling.
const char* kLaws = R"(
materials:
  - {name: soil, density: 2600, youngs_modulus: 5.0e6, poisson_ratio: 0.37}
  - {name: steel, density: 7800, youngs_modulus: 2.0e11, poisson_ratio: 0.3}
contacts:
  - {materials: [soil, soil], normal: hertz, tangential: history, cohesion: sjkr, rolling: epsd2,
     restitution: 0.22, friction: 0.5, rolling_friction: 0.28, cohesion_energy_density: 10540}
  - {materials: [soil, steel], normal: hertz, tangential: history, cohesion: sjkr, rolling: epsd2,
     restitution: 0.36, friction: 0.5, rolling_friction: 0.17, cohesion_energy_density: 1500}
templates:
  - {name: s4, material: soil, radius: 0.004}
walls:
  - {type: box, min: [0, 0, 0], max: [0.3, 0.08, 0.3], material: steel}
time_step: {dt: 1.0e-4}
)";

const char* kPaddle = R"(
meshes:
  - file: paddle.obj
    unit: mm
    material: steel
    offset: [0.15, 0.04, 0.14]
    rotation: {point: [0.15, 0.04, 0.14], axis: [0, 1, 0], rpm: 240}
)";

Deck deck_in(const fs::path& dir, const std::string& text) {
  write(dir / "deck.yaml", text);
  return load_deck((dir / "deck.yaml").string());
}

std::string error_of(const Deck& d, const fs::path& out) {
  try {
    export_liggghts(d, out);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(LiggghtsExport, ScriptCarriesLawsUnitsAndMeshInMetres) {
  const fs::path dir = scratch("export");
  write_paddle(dir / "paddle.obj");
  const Deck d = deck_in(dir, std::string(kLaws) + kPaddle + R"(
duration: 0.05
insertions:
  - {template: s4, region: {type: box, min: [0.01, 0.01, 0.01], max: [0.29, 0.07, 0.05]}, count: 200}
)");
  const LiggghtsCase c = export_liggghts(d, dir / "case", {{"paddle"}});
  const std::string s = slurp(dir / "case" / "in.deck");
  EXPECT_NE(s.find("units si\n"), std::string::npos);
  EXPECT_NE(s.find("hard_particles yes\n"), std::string::npos);  // steel E = 2e11 > 1e9
  EXPECT_NE(s.find("pair_style gran model hertz tangential history cohesion sjkr rolling_friction epsd2\n"),
            std::string::npos);
  // Type pairs (1 soil, 2 steel), row-major; steel-steel never touches: 0.
  EXPECT_NE(s.find("cohesionEnergyDensity peratomtypepair 2 10540 1500 1500 0\n"), std::string::npos) << s;
  EXPECT_NE(s.find("coefficientRollingFriction peratomtypepair 2 0.28000000000000003 0.17000000000000001 "
                   "0.17000000000000001 0\n"),
            std::string::npos);
  EXPECT_NE(s.find("coefficientRestitution peratomtypepair 2 0.22 0.35999999999999999 0.35999999999999999 0.5\n"),
            std::string::npos);
  EXPECT_NE(s.find("timestep 0.0001\n"), std::string::npos);
  // Particles fill 0.28 x 0.06 x 0.04 m of a 0.3 m tall box: MPI processes along x, not z.
  EXPECT_NE(s.find("processors * 1 1\nread_data"), std::string::npos) << s;
  // With the run's np the grid is explicit; the 0.28 m long bed is cut along x.
  LiggghtsExportOptions eo;
  eo.mesh_names = {"paddle"};
  eo.np = 2;
  export_liggghts(d, dir / "case2", eo);
  EXPECT_NE(slurp(dir / "case2" / "in.deck").find("processors 2 1 1\nread_data"), std::string::npos);
  EXPECT_NE(s.find("fix plane5 all wall/gran model hertz"), std::string::npos);  // six box planes
  EXPECT_NE(s.find("primitive type 2 zplane 0.29999999999999999"), std::string::npos);
  EXPECT_NE(s.find("mesh/surface/stress file paddle.stl type 2 reference_point 0.14999999999999999 0.040000000000000001 "
                   "0.14000000000000001"),
            std::string::npos);
  // 240 rpm: period 0.25 s about +y.
  EXPECT_NE(s.find("move/mesh mesh mesh0 rotate origin 0.14999999999999999 0.040000000000000001 0.14000000000000001 "
                   "axis 0 1 0 period 0.2500000000000"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("run 500\n"), std::string::npos);
  EXPECT_EQ(c.total_steps, 500);
  EXPECT_EQ(c.series_every, 10);  // the default 1 ms rows
  // The STL is in metres: the paddle's far end lies 0.12 m from the shaft.
  const std::string stl = slurp(dir / "case" / "paddle.stl");
  EXPECT_NE(stl.find("vertex 0.27000000000000002 0.036999999999999998 0.11000000000000001\n"), std::string::npos) << stl.substr(0, 400);
  // The data file holds the particles build_simulation inserts, in id order.
  const auto sim = build_simulation(d);
  const std::string data = slurp(dir / "case" / "particles.data");
  EXPECT_NE(data.find("200 atoms\n2 atom types\n"), std::string::npos);
  const auto& p = sim->particles();
  const int i0 = sim->index_of(0);
  std::ostringstream first;
  first.precision(17);
  first << "\n1 1 " << 2 * p.radius[i0] << " 2600 " << p.x[i0].x << " " << p.x[i0].y << " " << p.x[i0].z << "\n";
  EXPECT_NE(data.find(first.str()), std::string::npos) << first.str();
}

// LIGGGHTS 3.8 has no `balance`: the export picks the uniform grid whose
// fullest sub-domain holds the fewest particles. A rotary bin (bed 0.4 x
// 0.15 x 0.16 m) in a box with 1.6 m of travel behind it and 5 m of throw
// height above: x or z cuts leave one process with every particle, y cuts
// share them.
TEST(LiggghtsExport, ProcessorGridBalancesTheParticles) {
  std::vector<Vec3> x;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 15; ++j)
      for (int k = 0; k < 16; ++k) x.push_back({0.005 + 0.01 * i, 0.005 + 0.01 * j, 0.005 + 0.01 * k});
  const Vec3 lo{-1.63, -0.023, -0.1}, hi{0.52, 0.173, 5.4};
  EXPECT_EQ(liggghts_processor_grid(x, lo, hi, 1), (std::array<int, 3>{1, 1, 1}));
  EXPECT_EQ(liggghts_processor_grid(x, lo, hi, 2), (std::array<int, 3>{1, 2, 1}));
  EXPECT_EQ(liggghts_processor_grid(x, lo, hi, 3), (std::array<int, 3>{1, 3, 1}));
  // A compact bed in its own box: the longest side is cut.
  EXPECT_EQ(liggghts_processor_grid(x, {0, 0, 0}, {0.4, 0.15, 0.16}, 2), (std::array<int, 3>{2, 1, 1}));
  EXPECT_EQ(liggghts_processor_grid(x, {0, 0, 0}, {0.4, 0.15, 0.16}, 4), (std::array<int, 3>{4, 1, 1}));
  EXPECT_THROW(liggghts_processor_grid(x, lo, hi, 0), InputError);
}

TEST(LiggghtsExport, RefusesLawsLiggghtsCannotReproduceByName) {
  const fs::path dir = scratch("refuse");
  const std::string base = std::string(kLaws) + R"(
duration: 0.01
insertions:
  - {template: s4, region: {type: box, min: [0.01, 0.01, 0.01], max: [0.29, 0.07, 0.05]}, count: 20}
)";
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = base;
    const auto k = t.find(from);
    EXPECT_NE(k, std::string::npos) << from;
    t.replace(k, from.size(), to);
    return deck_in(dir, t);
  };
  std::string e = error_of(with("[soil, soil], normal: hertz", "[soil, soil], normal: jkr"), dir / "c");
  EXPECT_NE(e.find("'jkr'"), std::string::npos) << e;
  EXPECT_NE(e.find("[soil, soil]"), std::string::npos) << e;
  e = error_of(with("[soil, steel], normal: hertz, tangential: history, cohesion: sjkr",
                    "[soil, steel], normal: hertz, tangential: history, cohesion: edem_linear_v1"),
               dir / "c");
  EXPECT_NE(e.find("'edem_linear_v1'"), std::string::npos) << e;
  EXPECT_NE(e.find("[soil, steel]"), std::string::npos) << e;
  e = error_of(with("[soil, steel], normal: hertz, tangential: history, cohesion: sjkr, rolling: epsd2",
                    "[soil, steel], normal: hertz, tangential: history, cohesion: sjkr, rolling: cdt"),
               dir / "c");
  EXPECT_NE(e.find("rolling model 'epsd2' for [soil, soil] and 'cdt' for [soil, steel]"), std::string::npos) << e;
  e = error_of(with("rolling: epsd2,\n     restitution: 0.22", "rolling: edem_standard,\n     restitution: 0.22"),
               dir / "c");
  EXPECT_NE(e.find("'edem_standard'"), std::string::npos) << e;
  // The EDEM soil of the sample deck (hysteretic spring) is refused too.
  const Deck sample = load_deck(std::string(BIOTILL_SOURCE_DIR) + "/samples/dem/soil_bin_blade.yaml");
  e = error_of(sample, dir / "c");
  EXPECT_NE(e.find("'hysteretic_spring'"), std::string::npos) << e;
  // A refused export writes nothing.
  EXPECT_FALSE(fs::exists(dir / "c" / "in.deck"));
  // Mixed sub-models that are identical with a zero coefficient are fine:
  // no cohesion for soil-steel = sjkr with k = 0.
  const Deck ok = with("[soil, steel], normal: hertz, tangential: history, cohesion: sjkr",
                       "[soil, steel], normal: hertz, tangential: history, cohesion: none");
  EXPECT_NE(slurp(export_liggghts(ok, dir / "ok").dir / "in.deck").find("cohesionEnergyDensity peratomtypepair 2 10540 0 0 0"),
            std::string::npos);
}

TEST(LiggghtsRun, ErrorIsReportedWithLiggghtsOwnLine) {
  if (!liggghts_available()) GTEST_SKIP() << "liggghts is not installed (apt-get install liggghts openmpi-bin)";
  const fs::path dir = scratch("broken");
  const Deck d = deck_in(dir, std::string(kLaws) + R"(
duration: 0.001
insertions:
  - {template: s4, region: {type: box, min: [0.01, 0.01, 0.01], max: [0.29, 0.07, 0.05]}, count: 10}
)");
  // A wrapper breaks the exported script before (or after) the run, as a bad
  // input would, and hands it to the real LIGGGHTS.
  for (const bool before : {true, false}) {
    const fs::path wrap = dir / "broken_liggghts.sh";
    write(wrap, std::string("#!/bin/sh\n") +
                    (before ? "sed -i '1i bogus_command 1' in.deck\n" : "echo 'bogus_command 2' >> in.deck\n") +
                    "exec liggghts \"$@\"\n");
    fs::permissions(wrap, fs::perms::owner_all);
    LiggghtsRunOptions o;
    o.liggghts = wrap.string();
    std::string msg;
    try {
      run_liggghts(d, dir / "out", o);
    } catch (const InputError& e) {
      EXPECT_TRUE(before) << e.what();
      msg = e.what();
    } catch (const NumericalError& e) {
      EXPECT_FALSE(before) << e.what();
      msg = e.what();
    }
    EXPECT_NE(msg.find("ERROR: Unknown command: bogus_command"), std::string::npos) << msg;
    EXPECT_NE(msg.find("log.liggghts"), std::string::npos) << msg;
    const auto j = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
    EXPECT_EQ(j["status"], "failed");
    EXPECT_EQ(j["engine"], "liggghts");
  }
}

// A paddle turning at 240 rpm through a settled bed of 2500 cohesive 8 mm
// spheres (settled once in biotill, both runs start from its particles.csv):
// 0.1 s, 1000 steps. Before the paddle touches (step 10) the two engines'
// kinetic energies agree to 2 % (identical start and laws); over the run the
// mean torque about the shaft, the mean forces and the mean kinetic energy
// must agree within a quarter of the run's own spread (sd over the run).
TEST(LiggghtsRun, PaddleInSettledBedAgreesWithBundledEngine) {
  if (!liggghts_available()) GTEST_SKIP() << "liggghts is not installed (apt-get install liggghts openmpi-bin)";
  const fs::path dir = scratch("paddle");
  write_paddle(dir / "paddle.obj");
  {
    const Deck settle = deck_in(dir, std::string(kLaws) + R"(
duration: 0.4
outputs: {timeseries_interval: 0, particles_csv: true}
insertions:
  - {template: s4, region: {type: box, min: [0.005, 0.005, 0.005], max: [0.295, 0.075, 0.16]}, count: 2500}
)");
    auto sim = build_simulation(settle);
    RunOptions o;
    o.duration_s = settle.duration_s;
    o.out_dir = (dir / "bed").string();
    o.particles_csv = true;
    run_simulation(*sim, o);
  }
  const Deck d = deck_in(dir, std::string(kLaws) + kPaddle + R"(
duration: 0.1
insertions:
  - {template: s4, file: bed/particles.csv}
)");
  auto sim = build_simulation(d);
  RunOptions o;
  o.duration_s = d.duration_s;
  o.timeseries_interval_s = d.outputs.timeseries_interval_s;
  o.out_dir = (dir / "bundled").string();
  o.mesh_names = {"paddle"};
  run_simulation(*sim, o);
  LiggghtsRunOptions lo;
  lo.mesh_names = {"paddle"};
  const LiggghtsRunSummary ls = run_liggghts(d, dir / "liggghts", lo);
  EXPECT_EQ(ls.steps, 1000);
  EXPECT_EQ(ls.particles, 2500);  // none lost

  const CsvTable a = read_numeric_csv(dir / "bundled" / "timeseries.csv");
  const CsvTable b = read_numeric_csv(dir / "liggghts" / "timeseries.csv");
  ASSERT_EQ(a.rows.size(), 100u);
  ASSERT_EQ(b.rows.size(), 100u);
  EXPECT_DOUBLE_EQ(b.values("time_s").back(), 0.1);
  const double ke_a = a.values("kinetic_energy_J")[0], ke_b = b.values("kinetic_energy_J")[0];
  // The settled bed's residual 5e-5 J is carried by a few rattling spheres
  // (one 8 mm sphere at 4 cm/s holds 1 %): 0.02 % and 1.1 % apart for two bed
  // realizations (2026-12-17; the bed changes with the summation order).
  EXPECT_NEAR(ke_b, ke_a, 0.02 * ke_a) << "step 10, before the paddle reaches the soil";
  EXPECT_EQ(a.values("paddle_Taxis_Nm")[0], 0.0);
  EXPECT_EQ(b.values("paddle_Taxis_Nm")[0], 0.0);
  auto mean_sd = [](const std::vector<double>& v, double& sd) {
    double m = 0, q = 0;
    for (double x : v) m += x;
    m /= double(v.size());
    for (double x : v) q += (x - m) * (x - m);
    sd = std::sqrt(q / double(v.size()));
    return m;
  };
  for (const char* col : {"paddle_Taxis_Nm", "paddle_Fx_N", "paddle_Fz_N", "kinetic_energy_J"}) {
    double sa = 0, sb = 0;
    const double ma = mean_sd(a.values(col), sa), mb = mean_sd(b.values(col), sb);
    RecordProperty(std::string(col) + "_bundled", std::to_string(ma) + " sd " + std::to_string(sa));
    RecordProperty(std::string(col) + "_liggghts", std::to_string(mb) + " sd " + std::to_string(sb));
    EXPECT_GT(sa, 0) << col;
    EXPECT_NEAR(mb, ma, 0.25 * sa) << col << ": bundled " << ma << " sd " << sa << ", LIGGGHTS " << mb << " sd " << sb;
  }
  // The paddle really works the soil: about 1.5 N m against the rotation.
  double sd = 0;
  EXPECT_LT(mean_sd(a.values("paddle_Taxis_Nm"), sd), -0.5);
  const auto j = nlohmann::json::parse(slurp(dir / "liggghts" / "summary.json"));
  EXPECT_EQ(j["engine"], "liggghts");
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["timeseries_rows"], 100);
  EXPECT_GT(j["particle_steps_per_s"].get<double>(), 0);
}
