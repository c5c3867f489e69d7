#include "hidden_effects.hpp"

#include <fmt/format.h>

#include <fstream>
#include <random>

namespace biotill::studies::testing {

std::filesystem::path cache_root() { return std::filesystem::path(BIOTILL_BUILD_DIR) / "test-cache" / "diagnosis"; }

DiagnosisDeck tiny_deck() {
  const auto dir = cache_root();
  std::filesystem::create_directories(dir);
  const auto path = dir / "tiny_deck.yaml";
  std::ofstream(path) << "# tiny test bed: 20 mm particles, 500 x 200 x 150 mm\n"
                         "blade: it245\nsoil: yrd-loam\nscale: quick\nbin: 500x200x150\nradius-scale: 1.25\nseed: 3\n"
                         "roller-layout: seed002\nwall-slots: 32\n";
  return read_diagnosis_deck(path);
}

std::vector<Condition> tiny_conditions() {
  // 4 depths x 3 shaft speeds; one row per depth has a single blade (a
  // Latin pattern over the speeds), the other eight a two-blade roller.
  std::vector<Condition> c;
  const double depths[] = {50, 75, 100, 125}, rpms[] = {160, 240, 320};
  for (int d = 0; d < 4; ++d)
    for (int s = 0; s < 3; ++s) c.push_back({"it245", rpms[s], 0.5, depths[d], s == d % 3 ? 1 : 2});
  return c;
}

std::vector<ResponseMap> simulate(const std::vector<Condition>& conditions, const ModelExtensions& ext) {
  const ConditionSimulator sim(tiny_deck(), conditions, cache_root() / "beds");
  RunnerOptions ro;
  ro.workers = 2;
  ro.cache_dir = cache_root() / "jobs";
  JobRunner runner(sim.fingerprint(), [&sim](const ParamMap& p) { return sim.run_job(p); }, ro);
  ModelExtensions e = ext;
  e.idle_torque_Nm = 0;
  std::vector<Job> jobs;
  for (const auto& c : conditions) jobs.push_back({"truth", sim.job_params(c, e)});
  std::vector<ResponseMap> r = runner.run(jobs);
  for (std::size_t i = 0; i < r.size(); ++i)
    r[i] = with_idle_torque(r[i], ext.idle_torque_Nm, conditions[i].rpm, conditions[i].blades);
  return r;
}

MeasuredData noisy_data(const std::vector<Condition>& conditions, const std::vector<ResponseMap>& truth,
                        double noise_sd, std::uint64_t seed, const std::string& name) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> z(0, 1);
  const auto path = cache_root() / fmt::format("{}-{}.csv", name, seed);
  {
    std::ofstream o(path);
    o << "# hidden-effect test data: " << name << ", noise sd " << noise_sd << ", seed " << seed << "\n"
      << "blade,rpm,speed_m_s,depth_mm,blades,torque_Nm\n";
    for (std::size_t i = 0; i < conditions.size(); ++i) {
      const auto& c = conditions[i];
      o << fmt::format("{},{:g},{:g},{:g},{},{:.9g}\n", c.blade, c.rpm, c.speed, c.depth_mm, c.blades,
                       truth[i].at("torque_Nm") * (1 + noise_sd * z(rng)));
    }
  }
  return read_measured(path, tiny_deck());
}

DiagnosisResult run_diagnosis(const MeasuredData& data, bool confirm) {
  DiagnosisOptions o;
  o.workers = 2;
  o.cache_dir = cache_root() / "jobs";
  o.bed_cache = cache_root() / "beds";
  o.confirm = confirm;
  return diagnose(tiny_deck(), data, o);
}

std::string named(const DiagnosisResult& r) { return r.named < 0 ? "" : r.candidates[r.named].cause.key; }

std::string describe(const DiagnosisResult& r) {
  std::string s = fmt::format("base RMS {:.2f} %; {}\nresiduals: {}\n", r.base_rmse_percent, r.verdict, r.before.summary);
  for (const auto& c : r.candidates) {
    if (!c.tested) {
      s += fmt::format("  {}: not tested ({})\n", c.cause.key, c.cause.not_applicable);
      continue;
    }
    std::string th;
    for (double t : c.theta) th += fmt::format(" {:.4g}", t);
    s += fmt::format("  {}: held-out {:.2f} % gain {:+.0f} % p {:.3g} holm {:.3g} theta{}\n", c.cause.key,
                     c.heldout_rmse_percent, 100 * c.gain, c.p, c.p_holm, th);
  }
  return s;
}

}  // namespace biotill::studies::testing
