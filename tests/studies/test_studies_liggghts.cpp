// Studies on LIGGGHTS 3.8 (studies/engine.hpp, docs/studies.md "Engines"):
// the engine is in every job key, soils and extensions LIGGGHTS cannot
// reproduce are refused before any job, the diagnose deck's engine/np keys
// are validated by name, and a rotary job on LIGGGHTS gives the bundled
// engine's torque. The LIGGGHTS run skips only without liggghts/mpirun.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../cli/run_cli.hpp"
#include "biotill/common/error.hpp"
#include "biotill/dem/liggghts_run.hpp"
#include "biotill/studies/calibration.hpp"
#include "biotill/studies/condition_simulator.hpp"
#include "biotill/studies/engine.hpp"
#include "biotill/studies/virtual_test.hpp"

namespace fs = std::filesystem;

namespace biotill::studies {
namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("biotill_studies_lig_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The case of TillCli.LiggghtsRunGivesTheBundledTorque: IT245, 240 rpm,
// 0.5 m/s, 100 mm in a 400 x 150 x 160 mm quick hm-cohesive-loam bin.
RotaryTestOptions hm_case(const std::string& engine) {
  RotaryTestOptions o;
  o.soil = "hm-cohesive-loam";
  o.bin = tillage::BinSize{0.4, 0.15, 0.16};
  o.depth = 0.1;
  o.wall_slots = 16;
  o.engine.name = engine;
  return o;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(StudiesLiggghts, EngineIsInTheJobKey) {
  const VirtualTest b = rotary_test(hm_case("bundled")), l = rotary_test(hm_case("liggghts"));
  EXPECT_EQ(b.fingerprint.find("engine"), std::string::npos) << b.fingerprint;  // bundled keys as before
  EXPECT_EQ(l.fingerprint, b.fingerprint + " engine=liggghts-3.8");
  const ParamMap p{{kReplicateKey, 0}, {"soil_steel_friction", 0.5}};
  EXPECT_NE(job_key(b.fingerprint, p), job_key(l.fingerprint, p));
  EXPECT_EQ(JobRunner(l.fingerprint, l.run).key(p), job_key(l.fingerprint, p));  // the case folder's key
  // np only changes how a job is computed (as the worker count).
  RotaryTestOptions o4 = hm_case("liggghts");
  o4.engine.np = 4;
  EXPECT_EQ(rotary_test(o4).fingerprint, l.fingerprint);
  // The diagnosis simulator too.
  DiagnosisDeck d;
  d.soil = "hm-cohesive-loam";
  d.bin = tillage::BinSize{0.4, 0.15, 0.16};
  const std::vector<Condition> cond{{"", 240, 0.5, 100, 1}};
  const ConditionSimulator sb(d, cond);
  d.engine.name = "liggghts";
  const ConditionSimulator sl(d, cond);
  EXPECT_EQ(sb.fingerprint().find("engine"), std::string::npos);
  EXPECT_NE(sb.fingerprint(), sl.fingerprint());
  EXPECT_NE(job_key(sb.fingerprint(), sb.job_params(cond[0], {})), job_key(sl.fingerprint(), sl.job_params(cond[0], {})));
}

TEST(StudiesLiggghts, SoilsAndExtensionsLiggghtsCannotRunAreRefusedBeforeAnyJob) {
  RotaryTestOptions o = hm_case("liggghts");
  o.soil = "yrd-loam";
  std::string e = error_of([&] { rotary_test(o); });
  EXPECT_NE(e.find("cannot export to LIGGGHTS 3.8"), std::string::npos) << e;
  EXPECT_NE(e.find("'hysteretic_spring'"), std::string::npos) << e;
  o.engine.name = "bundled";
  EXPECT_EQ(error_of([&] { rotary_test(o); }), "");
  o.engine.np = 2;
  EXPECT_NE(error_of([&] { rotary_test(o); }).find("np = 2 applies to the liggghts engine"), std::string::npos);

  // Diagnosis: the soil in the constructor; the plough pan (bonds) per extension.
  DiagnosisDeck d;
  d.soil = "tobacco-clay";
  d.bin = tillage::BinSize{0.4, 0.15, 0.16};
  d.engine.name = "liggghts";
  d.source = "deck.yaml";
  const std::vector<Condition> cond{{"", 240, 0.5, 100, 1}};
  e = error_of([&] { ConditionSimulator(d, cond); });
  EXPECT_NE(e.find("engine liggghts"), std::string::npos) << e;
  EXPECT_NE(e.find("'jkr'"), std::string::npos) << e;
  d.soil = "hm-cohesive-loam";
  const ConditionSimulator sim(d, cond);
  EXPECT_EQ(sim.liggghts_problem({}), "");
  ModelExtensions pan;
  pan.pan_depth_mm = 80;
  pan.pan_stiffness = 4;
  EXPECT_NE(sim.liggghts_problem(pan).find("bonds"), std::string::npos) << sim.liggghts_problem(pan);
  ModelExtensions stones;
  stones.stone_fraction = 0.3;  // a cohesionless Hertz pair: LIGGGHTS runs it
  EXPECT_EQ(sim.liggghts_problem(stones), "");
  ModelExtensions adhesion;
  adhesion.extra_adhesion = 20000;  // more SJKR energy on the soil-steel pair
  EXPECT_EQ(sim.liggghts_problem(adhesion), "");
  d.ext = pan;  // the deck's own pan
  e = error_of([&] { ConditionSimulator(d, cond); });
  EXPECT_NE(e.find("bonds"), std::string::npos) << e;

  // The CLI: exit 2 naming the law, before any job (no job or case folder).
  const fs::path out = scratch("refused");
  const auto r = test::run_cli("calibrate --test rotary --soil yrd-loam --engine liggghts --np 2 --target torque_Nm=8 "
                               "--params " + std::string(BIOTILL_SOURCE_DIR) + "/samples/studies/chisel_params.yaml" +
                               " --bin 400x150x160 --no-cache --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("'hysteretic_spring'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "jobs"));
  EXPECT_FALSE(fs::exists(out / "liggghts"));
  const auto chisel = test::run_cli("calibrate --test chisel --engine liggghts --target draft_N=700 --params x --out " +
                                    out.string());
  EXPECT_EQ(chisel.code, 2);
  EXPECT_NE(chisel.err.find("--test rotary"), std::string::npos) << chisel.err;
  const auto np = test::run_cli("calibrate --test rotary --np 2 --target torque_Nm=8 --params x --out " + out.string());
  EXPECT_EQ(np.code, 2);
  EXPECT_NE(np.err.find("--np applies to --engine liggghts"), std::string::npos) << np.err;
}

TEST(StudiesLiggghts, DiagnosisDeckEngineKeys) {
  const fs::path dir = scratch("deck");
  auto read = [&](const std::string& text) {
    const fs::path f = dir / "deck.yaml";
    std::ofstream(f) << "soil: hm-cohesive-loam\n" << text;
    return read_diagnosis_deck(f);
  };
  const DiagnosisDeck d = read("engine: liggghts\nnp: 2\n");
  EXPECT_TRUE(d.engine.liggghts());
  EXPECT_EQ(d.engine.np, 2);
  EXPECT_NE(deck_yaml(d, d.ext, "h").find("engine: liggghts\nnp: 2\n"), std::string::npos);
  EXPECT_FALSE(read("").engine.liggghts());
  EXPECT_EQ(deck_yaml(read(""), {}, "h").find("engine"), std::string::npos);
  std::string e = error_of([&] { read("engine: fluent\n"); });
  EXPECT_NE(e.find("key 'engine'"), std::string::npos) << e;
  EXPECT_NE(e.find("'fluent'"), std::string::npos) << e;
  EXPECT_NE(e.find("bundled, liggghts"), std::string::npos) << e;
  e = error_of([&] { read("engine: liggghts\nnp: two\n"); });
  EXPECT_NE(e.find("key 'np'"), std::string::npos) << e;
  EXPECT_NE(e.find("'two'"), std::string::npos) << e;
  e = error_of([&] { read("engine: liggghts\nnp: 0\n"); });
  EXPECT_NE(e.find("np = 0"), std::string::npos) << e;
  e = error_of([&] { read("np: 2\n"); });
  EXPECT_NE(e.find("np = 2 applies to the liggghts engine"), std::string::npos) << e;
  bool listed_engine = false, listed_np = false;
  for (const auto& k : diagnosis_deck_keys()) listed_engine |= k.key == "engine", listed_np |= k.key == "np";
  EXPECT_TRUE(listed_engine && listed_np);
}

// A candidate cause LIGGGHTS cannot reproduce, named in --candidates: exit 2
// before any run (no job results, no LIGGGHTS case).
TEST(StudiesLiggghts, DiagnoseRefusesANamedCandidateLiggghtsCannotRun) {
  const fs::path dir = scratch("diagnose"), out = dir / "out";
  std::ofstream(dir / "deck.yaml") << "soil: hm-cohesive-loam\nbin: 400x150x160\nengine: liggghts\nnp: 1\n";
  std::ofstream(dir / "measured.csv") << "blade,rpm,speed_m_s,depth_mm,blades,torque_Nm\n"
                                         "it245,240,0.5,60,1,5\nit245,240,0.5,100,1,9\n";
  const auto r = test::run_cli("diagnose --measured " + (dir / "measured.csv").string() + " --deck " +
                               (dir / "deck.yaml").string() + " --candidates plough-pan --no-cache --out " +
                               out.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("candidate 'plough-pan' on engine liggghts"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bonds"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("simulating"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "liggghts"));
}

TEST(StudiesLiggghts, WorkersTimesNpStayWithinTheCores) {
  StudyEngine e;
  std::string note;
  EXPECT_EQ(engine_workers(e, 8, 2, &note), 8);  // bundled: as asked
  EXPECT_EQ(note, "");
  e.name = "liggghts";
  e.np = 2;
  EXPECT_EQ(engine_workers(e, 4, 8, &note), 4);
  EXPECT_EQ(note, "");
  EXPECT_EQ(engine_workers(e, 4, 4, &note), 2);
  EXPECT_NE(note.find("running 2 job(s) at a time"), std::string::npos) << note;
  e.np = 4;
  EXPECT_EQ(engine_workers(e, 3, 2, &note), 1);
  EXPECT_NE(note.find("oversubscribe"), std::string::npos) << note;
}

// One job of the rotary virtual test in both engines, from one bed: the
// mean drive torque agrees within 10 % (the chaotic spread between LIGGGHTS
// runs of different domain layouts is ~0.02 sd of the torque series, 0.4 N m
// of ~8 N m; docs/liggghts.md), the other responses are all there.
TEST(StudiesLiggghts, RotaryJobOnLiggghtsGivesTheBundledTorque) {
  if (!dem::liggghts_available("liggghts") || !dem::liggghts_available("mpirun"))
    GTEST_SKIP() << "liggghts or mpirun is not installed (apt-get install liggghts openmpi-bin; "
                    "scripts/install-deps.sh)";
  const fs::path beds = scratch("beds"), cases = scratch("cases");
  RotaryTestOptions ob = hm_case("bundled"), ol = hm_case("liggghts");
  ob.bed_cache = ol.bed_cache = beds;
  ol.engine.case_dir = cases;
  const VirtualTest tb = rotary_test(ob), tl = rotary_test(ol);
  const ParamMap p{{kReplicateKey, 0}};
  const ResponseMap rb = tb.run(p), rl = tl.run(p);
  RecordProperty("torque_bundled", std::to_string(rb.at("torque_Nm")));
  RecordProperty("torque_liggghts", std::to_string(rl.at("torque_Nm")));
  EXPECT_GT(rb.at("torque_Nm"), 2.0);  // the blade works the soil
  EXPECT_NEAR(rl.at("torque_Nm"), rb.at("torque_Nm"), 0.1 * rb.at("torque_Nm"));
  // The peak is one sample of a chaotic series (~ mean + 3.5 sd here): 67.6
  // vs 70.8 N m (4.7 %) and 81.0 vs 66.5 N m (18 %) for two realizations of
  // the bundled run (2026-12-17: another summation order; docs/liggghts.md).
  EXPECT_NEAR(rl.at("peak_torque_Nm"), rb.at("peak_torque_Nm"), 0.25 * rb.at("peak_torque_Nm"));
  EXPECT_NEAR(rl.at("power_kW"), rl.at("torque_Nm") * 240 * 2 * M_PI / 60 * 1e-3, 1e-9);
  EXPECT_EQ(rl.at("particles"), rb.at("particles"));
  for (const char* k : {"draft_N", "vertical_N"}) {
    ASSERT_TRUE(rl.count(k)) << k;
    EXPECT_NE(rl.at(k), 0.0) << k;  // from LIGGGHTS' mesh forces, not a placeholder
    EXPECT_EQ(std::signbit(rl.at(k)), std::signbit(rb.at(k))) << k;
  }
  // The job ran in its own case folder, named by its cache key.
  EXPECT_TRUE(fs::exists(cases / ("job-" + job_key(tl.fingerprint, p)) / "liggghts" / "liggghts" / "in.deck"));
}

// Two LIGGGHTS jobs on two workers at once: each in its own case folder,
// each its own result (soil-steel friction 0.3 vs 0.6 on one bed), both
// cached; the bundled engine with the same cache folder reads none of them.
TEST(StudiesLiggghts, ConcurrentJobsHaveTheirOwnCasesAndCacheEntries) {
  if (!dem::liggghts_available("liggghts") || !dem::liggghts_available("mpirun"))
    GTEST_SKIP() << "liggghts or mpirun is not installed (apt-get install liggghts openmpi-bin; "
                    "scripts/install-deps.sh)";
  const fs::path beds = scratch("beds2"), cases = scratch("cases2"), cache = scratch("jobs2");
  RotaryTestOptions ol = hm_case("liggghts");
  ol.bed_cache = beds;
  ol.engine.case_dir = cases;
  const VirtualTest tl = rotary_test(ol);
  RunnerOptions ro;
  ro.workers = 2;
  ro.cache_dir = cache;
  JobRunner runner = make_runner(tl, ro);
  const std::vector<Job> jobs{{"lo", {{kReplicateKey, 0}, {"soil_steel_friction", 0.3}}},
                              {"hi", {{kReplicateKey, 0}, {"soil_steel_friction", 0.6}}}};
  const auto r = runner.run(jobs);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(runner.stats().computed, 2u);
  for (const auto& j : jobs) {
    EXPECT_TRUE(fs::exists(cases / ("job-" + runner.key(j.params)) / "liggghts" / "liggghts" / "log.liggghts")) << j.name;
    EXPECT_TRUE(fs::exists(runner.cache_file(j.params))) << j.name;
  }
  EXPECT_NE(r[0].at("torque_Nm"), r[1].at("torque_Nm"));  // each job its own run, not a copy
  EXPECT_EQ(r[0].at("particles"), r[1].at("particles"));  // on one bed
  JobRunner again = make_runner(tl, ro);
  EXPECT_EQ(again.run(jobs)[1].at("torque_Nm"), r[1].at("torque_Nm"));
  EXPECT_EQ(again.stats().cached, 2u);
  RotaryTestOptions ob = ol;
  ob.engine = {};
  const VirtualTest tb = rotary_test(ob);
  JobRunner bundled = make_runner(tb, ro);
  bundled.run({jobs[0]});
  EXPECT_EQ(bundled.stats().computed, 1u);  // a LIGGGHTS result is never read for the bundled engine
  EXPECT_EQ(bundled.stats().cached, 0u);
}

// `biotill diagnose` with `engine: liggghts` end to end: two conditions,
// the analytic idle-torque candidate only (no runs beyond the base), the
// same --cache as a bundled diagnosis before it: the LIGGGHTS runs are
// computed (not read from the bundled results), each in its own case, and
// their torques agree with the bundled ones within 10 % (as the rotary job).
TEST(StudiesLiggghts, DiagnoseRunsItsConditionsOnLiggghts) {
  if (!dem::liggghts_available("liggghts") || !dem::liggghts_available("mpirun"))
    GTEST_SKIP() << "liggghts or mpirun is not installed (apt-get install liggghts openmpi-bin; "
                    "scripts/install-deps.sh)";
  const fs::path dir = scratch("diagnose_run"), cache = dir / "jobs", beds = dir / "beds";
  std::ofstream(dir / "measured.csv") << "blade,rpm,speed_m_s,depth_mm,blades,torque_Nm\n"
                                         "it245,240,0.5,80,1,9\nit245,240,0.5,100,1,12\n";
  auto diagnose = [&](const std::string& engine) {
    const fs::path deck = dir / (engine + ".yaml"), out = dir / engine;
    std::ofstream(deck) << "soil: hm-cohesive-loam\nbin: 400x150x160\nengine: " << engine << "\n";
    const auto r = test::run_cli("diagnose --measured " + (dir / "measured.csv").string() + " --deck " +
                                 deck.string() + " --candidates idle-torque --workers 2 --cache " + cache.string() +
                                 " --bed-cache " + beds.string() + " --out " + out.string());
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("(2 runs computed, 0 cached"), std::string::npos) << r.out;
    // errors.csv: ...,simulated,rel_error_percent per row.
    std::vector<double> sim;
    std::ifstream in(out / "errors.csv");
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#' || line.rfind("line,", 0) == 0) continue;
      const auto b = line.rfind(','), a = line.rfind(',', b - 1);
      sim.push_back(std::stod(line.substr(a + 1, b - a - 1)));
    }
    return sim;
  };
  const std::vector<double> b = diagnose("bundled"), l = diagnose("liggghts");
  ASSERT_EQ(b.size(), 2u);
  ASSERT_EQ(l.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    RecordProperty("torque_" + std::to_string(k), std::to_string(b[k]) + " bundled, " + std::to_string(l[k]) + " liggghts");
    EXPECT_GT(b[k], 2.0);
    EXPECT_NEAR(l[k], b[k], 0.1 * b[k]) << "row " << k;
  }
  int cases = 0;
  for (const auto& e : fs::directory_iterator(dir / "liggghts" / "liggghts")) cases += e.path().filename().string().rfind("job-", 0) == 0;
  EXPECT_EQ(cases, 2);
  EXPECT_FALSE(fs::exists(dir / "bundled" / "liggghts"));
}

}  // namespace
}  // namespace biotill::studies
