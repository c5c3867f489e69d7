// biotill till: a small IT245 run writes timeseries.csv, summary.json with
// a positive (resisting) torque, PNG plots and VTK, and reuses the cached bed;
// the same run from a YAML deck; bad input (unknown soil, malformed --bin,
// misspelt deck key) exits 2 naming what is wrong.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>

#include "biotill/dem/liggghts_run.hpp"
#include "run_cli.hpp"

namespace fs = std::filesystem;
using biotill::test::run_cli;
using biotill::test::slurp;

namespace {
fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("biotill_till_cli_" + name);
  fs::remove_all(d);
  return d;
}
}  // namespace

TEST(TillCli, SmallRunWritesSummaryAndReusesTheBed) {
  const fs::path out = fresh("run"), cache = fresh("cache");
  const std::string args = "till --blade it245 --rpm 240 --speed 0.5 --depth 60 --bin 400x150x160 --cache " +
                           cache.string() + " --out " + out.string();
  auto r = run_cli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("settled in"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  const auto& m = j["metrics"];
  EXPECT_GT(m["drive_torque_mean"]["value"].get<double>(), 0.0);  // the soil resists the rotation
  EXPECT_NEAR(m["kinematics_speed_ratio"]["value"].get<double>(),
              j["setup"]["radius_m"].get<double>() * 240 * 2 * M_PI / 60 / 0.5, 1e-9);
  EXPECT_NE(slurp(out / "timeseries.csv").find("drive_torque_Nm"), std::string::npos);
  for (const char* f : {"torque_vs_angle.png", "three_axis.png", "disturbed_profiles.png", "vtk/soil.pvd",
                        "vtk/blade.pvd"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_NE(r.out.find("plots:"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("particle-steps/s"), std::string::npos) << r.err;  // progress
  auto again = run_cli(args);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("from the cache"), std::string::npos) << again.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "summary.json"))["metrics"]["drive_torque_mean"], m["drive_torque_mean"]);
  // The same run as a deck; the command line wins over the deck.
  const fs::path deck = out / "run.yaml", out2 = fresh("deck");
  {
    std::ofstream d(deck);
    d << "blade: it245\nrpm: 240\nspeed: 0.5\ndepth: 60\nbin: 400x150x160\nvtk-frames: 0\ncache: "
      << cache.string() << "\nout: " << out2.string() << "\n";
  }
  auto fromdeck = run_cli("till " + deck.string());
  ASSERT_EQ(fromdeck.code, 0) << fromdeck.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(out2 / "summary.json"))["metrics"]["drive_torque_mean"],
            m["drive_torque_mean"]);
  EXPECT_FALSE(fs::exists(out2 / "vtk"));
  {
    std::ofstream d(deck);
    d << "blade: it245\nrmp: 240\n";
  }
  auto typo = run_cli("till " + deck.string() + " --out " + out2.string());
  EXPECT_EQ(typo.code, 2);
  EXPECT_NE(typo.err.find("run.yaml:2: key 'rmp'"), std::string::npos) << typo.err;
  EXPECT_NE(typo.err.find("did you mean 'rpm'"), std::string::npos) << typo.err;
  fs::remove_all(out);
  fs::remove_all(out2);
  fs::remove_all(cache);
}

TEST(TillCli, BadInputNamesTheProblem) {
  const fs::path out = fresh("bad");
  auto soil = run_cli("till --soil clay-moon --no-cache --out " + out.string());
  EXPECT_EQ(soil.code, 2);
  EXPECT_NE(soil.err.find("clay-moon"), std::string::npos) << soil.err;
  EXPECT_NE(soil.err.find("yrd-loam"), std::string::npos) << soil.err;
  auto bin = run_cli("till --bin 400x150 --no-cache --out " + out.string());
  EXPECT_EQ(bin.code, 2);
  EXPECT_NE(bin.err.find("--bin '400x150'"), std::string::npos) << bin.err;
  auto slots = run_cli("till --wall-slots 40 --no-cache --out " + out.string());
  EXPECT_EQ(slots.code, 2);
  EXPECT_NE(slots.err.find("--wall-slots"), std::string::npos) << slots.err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

// The sample deck is read (blade, soil, rpm, ...) and a bad override is
// reported before any bed is prepared.
TEST(TillCli, SampleDeckIsReadAndCheckedBeforeTheBed) {
  const fs::path out = fresh("sample");
  auto r = run_cli("till " + (fs::path(BIOTILL_SOURCE_DIR) / "samples/tillage/baseline.yaml").string() +
                   " --depth 1000 --no-cache --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("beyond the bin"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("preparing"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST(TillCli, BladeMeshFileIsTilledAsItIs) {
  const fs::path dir = fresh("file");
  fs::create_directories(dir);
  const fs::path stl = dir / "it245.stl";
  ASSERT_EQ(run_cli("blade it245 --out " + stl.string()).code, 0);
  auto r = run_cli("till --blade " + stl.string() + " --depth 60 --bin 400x150x160 --no-cache --out " +
                   (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
  EXPECT_EQ(j["setup"]["blade"], "it245");
  EXPECT_GT(j["metrics"]["drive_torque_mean"]["value"].get<double>(), 0.0);
  fs::remove_all(dir);
}

// --engine liggghts (docs/liggghts.md "Tillage on LIGGGHTS"): the same IT245
// case (2 245-particle hm-cohesive-loam bed, 100 mm deep, 240 rpm, 0.5 m/s,
// 3 065 steps) in both engines from one cached bed. The steady-window mean
// drive torque agrees within 0.1 of the bundled series' sd (measured
// 2026-12-17: 8.097 vs 7.981 N m, sd 18.1, 0.006 sd; np 2 under mpirun gave
// 7.981 too, but takes 4x longer on the shared 2-core machine, so not here).
// Outputs LIGGGHTS cannot give are left out and named in summary.json "notes".
TEST(TillCli, LiggghtsRunGivesTheBundledTorque) {
  if (!biotill::dem::liggghts_available("liggghts"))
    GTEST_SKIP() << "liggghts is not installed (apt-get install liggghts openmpi-bin; scripts/install-deps.sh)";
  const fs::path cache = fresh("lig_cache"), ob = fresh("lig_bundled"), ol = fresh("lig_liggghts");
  const std::string args = "till --soil hm-cohesive-loam --blade it245 --rpm 240 --speed 0.5 --depth 100 "
                           "--bin 400x150x160 --vtk-frames 0 --cache " + cache.string();
  auto b = run_cli(args + " --out " + ob.string());
  ASSERT_EQ(b.code, 0) << b.err;
  fs::create_directories(ol);
  { std::ofstream(ol / "blade_wear.csv") << "stale\n"; }  // a stale output of an earlier run goes
  auto l = run_cli(args + " --engine liggghts --out " + ol.string());
  ASSERT_EQ(l.code, 0) << l.err;
  EXPECT_NE(l.err.find("from the cache"), std::string::npos) << l.err;
  EXPECT_NE(l.out.find("(liggghts)"), std::string::npos) << l.out;

  const auto jb = nlohmann::json::parse(slurp(ob / "summary.json"));
  const auto jl = nlohmann::json::parse(slurp(ol / "summary.json"));
  auto metric = [](const nlohmann::json& j, const char* k) { return j["metrics"][k]["value"].get<double>(); };
  const double mb = metric(jb, "drive_torque_mean"), sb = metric(jb, "drive_torque_std");
  const double ml = metric(jl, "drive_torque_mean");
  RecordProperty("torque_bundled", std::to_string(mb) + " sd " + std::to_string(sb));
  RecordProperty("torque_liggghts", std::to_string(ml));
  EXPECT_GT(mb, 2.0);  // the blade works the soil
  EXPECT_NEAR(ml, mb, 0.1 * sb) << "bundled " << mb << " sd " << sb << ", LIGGGHTS " << ml;
  EXPECT_NEAR(metric(jl, "drive_torque_std"), sb, 0.15 * sb);
  EXPECT_EQ(metric(jl, "drive_torque_samples"), metric(jb, "drive_torque_samples"));  // same steps and sampling
  EXPECT_EQ(jb["engine"], "bundled");
  EXPECT_EQ(jl["engine"], "liggghts");
  EXPECT_TRUE(jb["notes"].empty());
  const std::string notes = jl["notes"].dump();
  for (const char* n : {"blade wear", "disturbed profiles", "soil thrown", "disturbance intensity", "VTK"})
    EXPECT_NE(notes.find(n), std::string::npos) << n << " in " << notes;
  const auto& ml_metrics = jl["metrics"];
  EXPECT_FALSE(ml_metrics.contains("wear_total_volume"));
  EXPECT_FALSE(ml_metrics.contains("disturbed_longitudinal_area"));
  EXPECT_FALSE(ml_metrics.contains("soil_thrown_crossed_count"));
  EXPECT_TRUE(ml_metrics.contains("mixing_omi"));  // from the start and end positions
  for (const char* f : {"timeseries.csv", "torque_vs_angle.csv", "torque_vs_angle.png", "liggghts/liggghts/in.deck"})
    EXPECT_TRUE(fs::exists(ol / f)) << f;
  for (const char* f : {"blade_wear.csv", "disturbed_profiles.csv", "disturbed_profiles.png", "vtk"})
    EXPECT_FALSE(fs::exists(ol / f)) << f;
  EXPECT_NE(slurp(ol / "liggghts/liggghts/in.deck").find("curvature 14.99"), std::string::npos);  // cos 15 deg
  for (const fs::path& d : {cache, ob, ol}) fs::remove_all(d);
}

// Laws LIGGGHTS cannot reproduce are refused by name before the bed is
// prepared (no LIGGGHTS needed); a bad --engine or --np names the value.
TEST(TillCli, LiggghtsEngineRefusesSoilsAndBadValues) {
  const fs::path out = fresh("lig_bad");
  auto yrd = run_cli("till --soil yrd-loam --engine liggghts --no-cache --out " + out.string());
  EXPECT_EQ(yrd.code, 2) << yrd.err;
  EXPECT_NE(yrd.err.find("cannot export to LIGGGHTS 3.8"), std::string::npos) << yrd.err;
  EXPECT_NE(yrd.err.find("'hysteretic_spring'"), std::string::npos) << yrd.err;
  EXPECT_NE(yrd.err.find("[soil, soil]"), std::string::npos) << yrd.err;
  EXPECT_EQ(yrd.err.find("preparing"), std::string::npos) << yrd.err;
  auto clay = run_cli("till --soil tobacco-clay --engine liggghts --no-cache --out " + out.string());
  EXPECT_EQ(clay.code, 2) << clay.err;
  EXPECT_NE(clay.err.find("'jkr'"), std::string::npos) << clay.err;
  auto engine = run_cli("till --engine fluent --no-cache --out " + out.string());
  EXPECT_EQ(engine.code, 2);
  EXPECT_NE(engine.err.find("fluent"), std::string::npos) << engine.err;
  EXPECT_NE(engine.err.find("--engine"), std::string::npos) << engine.err;
  auto np = run_cli("till --np 4 --no-cache --out " + out.string());
  EXPECT_EQ(np.code, 2);
  EXPECT_NE(np.err.find("--np applies to --engine liggghts"), std::string::npos) << np.err;
  auto np0 = run_cli("till --engine liggghts --np 0 --no-cache --out " + out.string());
  EXPECT_EQ(np0.code, 2);
  EXPECT_NE(np0.err.find("--np"), std::string::npos) << np0.err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}
