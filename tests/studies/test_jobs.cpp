// Job runner: disk cache and resume (a second run computes nothing; a
// deleted result is recomputed alone), identical results on 1 and 2 workers,
// duplicates computed once, the first failure rethrown after the others ran.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include "biotill/common/build_id.hpp"
#include "biotill/common/error.hpp"
#include "biotill/studies/bed_pool.hpp"
#include "biotill/studies/jobs.hpp"
#include "biotill/studies/virtual_test.hpp"

using namespace biotill;
using namespace biotill::studies;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("biotill_studies_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::vector<Job> grid_jobs(int n) {
  std::vector<Job> jobs;
  for (int i = 0; i < n; ++i)
    jobs.push_back({"j" + std::to_string(i), {{"a", 0.1 * i}, {"b", 1.0 / (i + 1)}, {kReplicateKey, 0}}});
  return jobs;
}
}  // namespace

TEST(StudiesJobs, CacheResumesAndRecomputesOnlyMissing) {
  const fs::path dir = fresh_dir("cache");
  std::atomic<int> calls{0};
  JobFunction fn = [&](const ParamMap& p) {
    ++calls;
    return ResponseMap{{"y_N", p.at("a") * 3 + p.at("b")}};
  };
  RunnerOptions o;
  o.cache_dir = dir;
  o.workers = 2;
  const auto jobs = grid_jobs(6);
  std::vector<ResponseMap> first;
  {
    JobRunner r("fp", fn, o);
    first = r.run(jobs);
    EXPECT_EQ(r.stats().computed, 6u);
    EXPECT_EQ(r.stats().cached, 0u);
  }
  EXPECT_EQ(calls.load(), 6);
  JobRunner again("fp", fn, o);
  const auto second = again.run(jobs);
  EXPECT_EQ(calls.load(), 6);  // nothing computed
  EXPECT_EQ(again.stats().cached, 6u);
  EXPECT_EQ(first, second);
  fs::remove(again.cache_file(jobs[3].params));
  const auto third = again.run(jobs);
  EXPECT_EQ(calls.load(), 7);  // only the deleted one
  EXPECT_EQ(third, first);
  // Another fingerprint is another study: nothing shared.
  JobRunner other("fp2", fn, o);
  other.run(jobs);
  EXPECT_EQ(calls.load(), 13);
  // A corrupt file is recomputed, not trusted.
  { std::ofstream(again.cache_file(jobs[0].params)) << "{not json"; }
  EXPECT_EQ(again.run(jobs), first);
  EXPECT_EQ(calls.load(), 14);
  fs::remove_all(dir);
}

TEST(StudiesJobs, SameResultsOnOneAndTwoWorkersAndProgress) {
  const VirtualTest t = analytic_test(3.0, 7);
  std::vector<Job> jobs;
  for (int i = 0; i < 20; ++i)
    jobs.push_back({"a" + std::to_string(i),
                    {{"soil_steel_friction", 0.3 + 0.015 * i}, {"yield_strength", 30000 + 1000 * i}, {kReplicateKey, i % 3}}});
  RunnerOptions o1, o2;
  o2.workers = 2;
  std::vector<Progress> seen;
  o2.progress = [&](const Progress& p) { seen.push_back(p); };
  JobRunner r1(t.fingerprint, t.run, o1), r2(t.fingerprint, t.run, o2);
  const auto a = r1.run(jobs), b = r2.run(jobs);
  EXPECT_EQ(a, b);  // bitwise
  ASSERT_EQ(seen.size(), 20u);
  EXPECT_EQ(seen.back().done, 20u);
  EXPECT_EQ(seen.back().total, 20u);
  EXPECT_EQ(seen.back().computed, 20u);
  EXPECT_DOUBLE_EQ(seen.back().eta_s, 0.0);
  // Replicates differ (fresh noise), repeated settings do not.
  EXPECT_NE(a[0].at("draft_N"), r1.run({{"x", {{"soil_steel_friction", 0.3}, {"yield_strength", 30000}, {kReplicateKey, 1}}}})[0].at("draft_N"));
}

TEST(StudiesJobs, DuplicatesOnceAndFailuresAfterTheRest) {
  const fs::path dir = fresh_dir("fail");
  std::atomic<int> calls{0};
  JobFunction fn = [&](const ParamMap& p) {
    ++calls;
    if (p.at("a") == 0.2) throw InputError("bad a");
    return ResponseMap{{"y", p.at("a")}};
  };
  RunnerOptions o;
  o.cache_dir = dir;
  o.workers = 2;
  o.stop_on_failure = false;
  JobRunner r("fp", fn, o);
  auto jobs = grid_jobs(5);
  jobs.push_back(jobs[1]);  // duplicate
  EXPECT_THROW(r.run(jobs), InputError);
  EXPECT_EQ(calls.load(), 5);
  // The four good results were cached: only the failing one is tried again.
  EXPECT_THROW(r.run(jobs), InputError);
  EXPECT_EQ(calls.load(), 6);
  jobs.erase(jobs.begin() + 2);
  const auto res = r.run(jobs);
  EXPECT_EQ(calls.load(), 6);
  EXPECT_DOUBLE_EQ(res.back().at("y"), 0.1);
  fs::remove_all(dir);
}

TEST(StudiesJobs, CacheRefusesResultsOfAnotherBuild) {
  const fs::path dir = fresh_dir("build");
  std::atomic<int> calls{0};
  JobFunction fn = [&](const ParamMap& p) {
    ++calls;
    return ResponseMap{{"y", p.at("a")}};
  };
  RunnerOptions o;
  o.cache_dir = dir;
  const auto jobs = grid_jobs(3);
  JobRunner(("fp"), fn, o).run(jobs);
  EXPECT_EQ(calls.load(), 3);
  JobRunner same("fp", fn, o);
  same.run(jobs);
  EXPECT_EQ(calls.load(), 3);  // this build's results are reused
  EXPECT_EQ(same.stats().cached, 3u);
  biotill::detail::override_build_id("biotill-other-build");
  JobRunner other("fp", fn, o);
  other.run(jobs);
  EXPECT_EQ(calls.load(), 6);  // another build: computed again
  EXPECT_EQ(other.stats().other_build, 3u);
  biotill::detail::override_build_id("biotill-third-build");
  o.reuse_other_builds = true;
  JobRunner reuse("fp", fn, o);
  reuse.run(jobs);
  EXPECT_EQ(calls.load(), 6);  // asked for: reused
  biotill::detail::override_build_id("");
  fs::remove_all(dir);
}

TEST(StudiesJobs, AFailureStopsTheBatchAndIsCounted) {
  // One worker, jobs in order: 0 and 1 succeed, 2 fails, 3 and 4 are never
  // started; progress counts the failure and the skipped jobs.
  const fs::path dir = fresh_dir("stop");
  std::atomic<int> calls{0};
  JobFunction fn = [&](const ParamMap& p) {
    ++calls;
    if (p.at("a") == 0.2) throw NumericalError("bed not settled");
    return ResponseMap{{"y", p.at("a")}};
  };
  RunnerOptions o;
  o.cache_dir = dir;
  Progress last;
  o.progress = [&](const Progress& p) { last = p; };
  JobRunner r("fp", fn, o);
  const auto jobs = grid_jobs(5);
  EXPECT_THROW(r.run(jobs), NumericalError);
  EXPECT_EQ(calls.load(), 3);
  EXPECT_EQ(last.failed, 1u);
  EXPECT_EQ(last.computed, 2u);
  EXPECT_EQ(last.skipped, 2u);
  EXPECT_EQ(last.done, 3u);
  // Again: 0 and 1 from the cache, 2 fails at once.
  EXPECT_THROW(r.run(jobs), NumericalError);
  EXPECT_EQ(calls.load(), 4);
  EXPECT_EQ(last.cached, 2u);
  fs::remove_all(dir);
}

TEST(StudiesJobs, SharedSetupBuildersRunFirstAndResultsDoNotChange) {
  // Jobs 0..5 on "beds" 0,0,1,1,2,0; bed 2 is ready (cached): the builders are
  // the first jobs of beds 0 and 1, the rest follow in job order.
  const std::vector<double> bed{0, 0, 1, 1, 2, 0};
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < bed.size(); ++i)
    jobs.push_back({"j" + std::to_string(i), {{"bed", bed[i]}, {"x", double(i)}}});
  std::atomic<int> calls{0};
  JobFunction fn = [&](const ParamMap& p) {
    ++calls;
    return ResponseMap{{"y", 10 * p.at("bed") + p.at("x")}};
  };
  RunnerOptions o;
  o.workers = 2;
  o.setup.key = [](const ParamMap& p) { return fmt::format("bed{:g}", p.at("bed")); };
  o.setup.ready = [](const std::string& k) { return k == "bed2"; };
  JobRunner r("fp", fn, o);
  EXPECT_EQ(r.schedule(jobs), (std::vector<std::size_t>{0, 2, 1, 3, 4, 5}));
  const auto a = r.run(jobs);
  EXPECT_EQ(calls.load(), 6);
  for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_DOUBLE_EQ(a[i].at("y"), 10 * bed[i] + i);
  // Without a set-up: job order, the same results.
  JobRunner plain("fp", fn, {});
  EXPECT_EQ(plain.schedule(jobs), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(plain.run(jobs), a);
  // A key function that throws leaves the job to raise its own error.
  o.setup.key = [](const ParamMap& p) -> std::string {
    if (p.at("x") == 1) throw InputError("bad");
    return "k";
  };
  JobRunner throwing("fp", fn, o);
  EXPECT_EQ(throwing.schedule(jobs), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
}

TEST(StudiesBedPool, AFailedBedIsNotPreparedAgain) {
  // A bed that cannot settle in its time: the first job prepares it and
  // fails; every later job of that bed gets the same error at once.
  tillage::BinSpec s;
  s.size = tillage::BinSize{0.15, 0.12, 0.08};
  s.settle.min_time = 0;
  s.settle.max_time = 0.04;  // still falling
  int checks = 0;
  s.progress = [&](const tillage::BedProgress&) { ++checks; };
  BedPool pool({});
  std::string first;
  try {
    pool.get(s);
  } catch (const NumericalError& e) {
    first = e.what();
  }
  EXPECT_NE(first.find("not settled after"), std::string::npos) << first;
  const int after_first = checks;
  EXPECT_GT(after_first, 0);
  std::string second;
  try {
    pool.get(s);
  } catch (const NumericalError& e) {
    second = e.what();
  }
  EXPECT_EQ(second, first);
  EXPECT_EQ(checks, after_first);  // no second preparation
}
