// Model-discrepancy diagnosis: base runs, residuals, candidate causes fitted
// on training folds, held-out gain, the named cause and its confirmation.
#include "biotill/studies/diagnosis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <thread>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

#include "biotill/common/error.hpp"
#include "biotill/common/spelling.hpp"
#include "biotill/tillage/presets.hpp"

namespace biotill::studies {

namespace {

/// Simulated responses per (row, extension), looked up by job key.
class RunTable {
 public:
  RunTable(const ConditionSimulator& sim, JobRunner& runner) : sim_(sim), runner_(runner) {}
  void want(const Condition& c, const ModelExtensions& e) {
    const ParamMap p = sim_.job_params(c, e);
    const std::string k = runner_.key(p);
    if (index_.count(k)) return;
    index_[k] = jobs_.size();
    jobs_.push_back({fmt::format("{}-{:g}rpm-{:g}mm-{}", c.blade, c.rpm, c.depth_mm, jobs_.size()), p});
  }
  void run() {
    const auto r = runner_.run(jobs_);
    for (std::size_t i = 0; i < r.size(); ++i) results_[runner_.key(jobs_[i].params)] = r[i];
  }
  const ResponseMap& get(const Condition& c, const ModelExtensions& e) const {
    const auto it = results_.find(runner_.key(sim_.job_params(c, e)));
    if (it == results_.end()) throw NumericalError("diagnosis: a run was not simulated (internal)");
    return it->second;
  }
  std::size_t size() const { return jobs_.size(); }

 private:
  const ConditionSimulator& sim_;
  JobRunner& runner_;
  std::vector<Job> jobs_;
  std::map<std::string, std::size_t> index_;
  std::map<std::string, ResponseMap> results_;
};

/// Cartesian product of per-parameter value lists.
std::vector<std::vector<double>> product(const std::vector<std::vector<double>>& values) {
  std::vector<std::vector<double>> out = {{}};
  for (const auto& vals : values) {
    std::vector<std::vector<double>> next;
    for (const auto& n : out)
      for (double v : vals) {
        auto m = n;
        m.push_back(v);
        next.push_back(m);
      }
    out = next;
  }
  return out;
}

/// Every simulated parameter combination of a candidate (grid nodes).
std::vector<std::vector<double>> grid_nodes(const CandidateCause& c) {
  std::vector<std::vector<double>> values;
  for (const auto& p : c.params) {
    values.push_back(p.levels);
    if (!p.discrete) values.back().insert(values.back().begin(), p.null_value);
  }
  return product(values);
}

int continuous_index(const CandidateCause& c) {
  for (std::size_t k = 0; k < c.params.size(); ++k)
    if (!c.params[k].discrete) return static_cast<int>(k);
  return -1;
}

struct Model {
  const CandidateCause* cause = nullptr;  // nullptr: base
  const std::vector<MeasuredRow>* rows = nullptr;
  const std::vector<ResponseMap>* base = nullptr;
  const RunTable* runs = nullptr;
  ModelExtensions base_ext;
  double deck_idle = 0;
  double idle_max = 0;

  ResponseMap node(std::size_t i, const std::vector<double>& theta) const {
    const Condition& cd = (*rows)[i].condition;
    if (!cause->affects(cd, theta)) return (*base)[i];
    ModelExtensions e = base_ext;
    cause->apply(e, theta);
    return with_idle_torque(runs->get(cd, e), deck_idle, cd.rpm, cd.blades);
  }
  ResponseMap predict(std::size_t i, const std::vector<double>& theta) const {
    const Condition& cd = (*rows)[i].condition;
    if (cause->analytic) return with_idle_torque((*base)[i], theta[0], cd.rpm, cd.blades);
    const int k = continuous_index(*cause);
    if (k < 0) return node(i, theta);
    std::vector<double> nodes = cause->params[k].levels;
    nodes.insert(nodes.begin(), cause->params[k].null_value);
    const double x = std::clamp(theta[k], nodes.front(), nodes.back());
    std::size_t j = 0;
    while (j + 2 < nodes.size() && x > nodes[j + 1]) ++j;
    auto ta = theta, tb = theta;
    ta[k] = nodes[j], tb[k] = nodes[j + 1];
    const double w = (x - nodes[j]) / (nodes[j + 1] - nodes[j]);
    const ResponseMap a = node(i, ta), b = node(i, tb);
    ResponseMap r;
    for (const auto& [name, va] : a) r[name] = va + w * (b.at(name) - va);
    return r;
  }
  double loss(const std::vector<std::size_t>& idx, const std::vector<double>& theta) const {
    double s = 0;
    for (std::size_t i : idx) s += row_squared_error((*rows)[i], predict(i, theta));
    return s;
  }
  /// Least squares over the rows `idx`: discrete levels enumerated, the
  /// continuous parameter on a 201-point grid refined by golden section.
  std::vector<double> fit(const std::vector<std::size_t>& idx) const {
    const int k = cause->analytic ? 0 : continuous_index(*cause);
    std::vector<std::vector<double>> values;  // discrete levels; the continuous one is searched below
    for (const auto& p : cause->params) values.push_back(p.discrete ? p.levels : std::vector<double>{p.null_value});
    const auto combos = product(values);
    std::vector<double> best;
    double best_loss = 1e300;
    for (auto theta : combos) {
      if (k < 0) {
        const double l = loss(idx, theta);
        if (l < best_loss) best_loss = l, best = theta;
        continue;
      }
      const auto& p = cause->params[k];
      const double lo = p.null_value, hi = cause->analytic ? idle_max : p.levels.back();
      const int n = 200;
      int arg = 0;
      double lb = 1e300;
      for (int g = 0; g <= n; ++g) {
        theta[k] = lo + (hi - lo) * g / n;
        const double l = loss(idx, theta);
        if (l < lb - 1e-15 * std::abs(lb)) lb = l, arg = g;
      }
      double a = lo + (hi - lo) * std::max(0, arg - 1) / n, b = lo + (hi - lo) * std::min(n, arg + 1) / n;
      const double phi = 0.5 * (std::sqrt(5.0) - 1);
      for (int it = 0; it < 60 && b - a > 1e-12 * (1 + std::abs(hi)); ++it) {
        const double c1 = b - phi * (b - a), c2 = a + phi * (b - a);
        auto t1 = theta, t2 = theta;
        t1[k] = c1, t2[k] = c2;
        if (loss(idx, t1) <= loss(idx, t2)) b = c2;
        else a = c1;
      }
      theta[k] = 0.5 * (a + b);
      double l = loss(idx, theta);
      if (lb < l) theta[k] = lo + (hi - lo) * arg / n, l = lb;
      if (l < best_loss) best_loss = l, best = theta;
    }
    return best;
  }
};

double rms_percent(const std::vector<double>& sq) {
  return 100 * std::sqrt(std::accumulate(sq.begin(), sq.end(), 0.0) / double(sq.size()));
}

std::string theta_text(const CandidateCause& c, const std::vector<double>& t) {
  std::string s;
  for (std::size_t k = 0; k < c.params.size(); ++k)
    s += fmt::format("{}{} = {:.4g} {}", s.empty() ? "" : ", ", c.params[k].key, t[k], c.params[k].unit);
  return s.empty() ? "no parameter" : s;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

double row_squared_error(const MeasuredRow& m, const ResponseMap& predicted) {
  double s = 0;
  int n = 0;
  for (const auto& [resp, v] : m.value) {
    const auto it = predicted.find(resp);
    if (it == predicted.end()) continue;
    const double e = (it->second - v) / v;
    s += e * e;
    ++n;
  }
  if (n == 0) throw InputError("row on line " + std::to_string(m.line) + ": no simulated response to compare");
  return s / n;
}

double sign_flip_p(const std::vector<double>& d, std::uint64_t seed) {
  const std::size_t n = d.size();
  if (n == 0) return 1.0;
  const double obs = std::accumulate(d.begin(), d.end(), 0.0);
  double scale = 0;
  for (double x : d) scale += std::abs(x);
  if (scale == 0) return 1.0;
  const double tol = 1e-12 * scale;
  if (n <= 16) {
    std::size_t count = 0;
    const std::size_t total = std::size_t(1) << n;
    for (std::size_t mask = 0; mask < total; ++mask) {
      double s = 0;
      for (std::size_t i = 0; i < n; ++i) s += (mask >> i & 1) ? -d[i] : d[i];
      if (s >= obs - tol) ++count;
    }
    return double(count) / double(total);
  }
  std::mt19937_64 rng(seed);
  const int N = 65536;
  int count = 0;
  for (int k = 0; k < N; ++k) {
    double s = 0;
    for (std::size_t i = 0; i < n; ++i) s += (rng() & 1) ? -d[i] : d[i];
    if (s >= obs - tol) ++count;
  }
  return (1.0 + count) / (1.0 + N);
}

DiagnosisResult diagnose(const DiagnosisDeck& deck, const MeasuredData& data, const DiagnosisOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(opt.alpha > 0 && opt.alpha < 1)) throw InputError(fmt::format("--alpha {:g} must be in (0, 1)", opt.alpha));
  if (!(opt.min_gain >= 0 && opt.min_gain < 1)) throw InputError(fmt::format("--min-gain {:g} must be in [0, 1)", opt.min_gain));
  if (opt.folds < 0 || opt.folds == 1) throw InputError("--folds must be 0 (automatic) or >= 2");
  if (opt.workers < 1) throw InputError("--workers must be >= 1");
  for (const auto& k : opt.only)
    if (std::find(candidate_keys().begin(), candidate_keys().end(), k) == candidate_keys().end()) {
      const std::string near = closest_spelling(k, candidate_keys());
      throw InputError(fmt::format("candidate '{}' is not in the library (idle-torque, roller, stones, adhesion, "
                                   "plough-pan, strain-rate){}", k, near.empty() ? "" : "; did you mean '" + near + "'?"));
    }
  auto log = [&](const std::string& s) {
    if (opt.log) opt.log(s);
  };
  DiagnosisResult R;
  R.data = data;
  R.deck_text = read_text(deck.source);
  R.deck_source = deck.source;
  const std::size_t n = data.rows.size();
  std::vector<Condition> conditions;
  for (const auto& r : data.rows) conditions.push_back(r.condition);
  const ConditionSimulator sim(deck, conditions, opt.bed_cache, opt.bed_progress, opt.reuse_other_builds);
  const tillage::SoilPreset preset = tillage::soil_preset(deck.soil, tillage::scale_from_name(deck.scale));
  std::vector<CandidateCause> lib =
      candidate_library(data, deck, opt.levels, preset.nominal_radius * deck.radius_scale * 1e3);
  // The roller acts on the multi-blade rows whose blades can be built as a
  // roller (blade types that fit the bin); the other rows keep the base run.
  for (auto& c : lib) {
    if (!c.not_applicable.empty() || c.key != "roller") continue;
    std::string why;
    std::set<std::string> ok;
    for (const auto& cd : conditions)
      if (cd.blades > 1) {
        const std::string w = sim.roller_problem(cd.blade);
        if (w.empty()) ok.insert(cd.blade);
        else if (why.empty()) why = "blade '" + cd.blade + "': " + w;
      }
    if (ok.empty()) c.not_applicable = why;
    else if (!why.empty()) R.warnings.push_back("roller candidate: " + why + " (those rows keep the one-blade run)");
    c.affects = [ok](const Condition& cd, const std::vector<double>&) { return cd.blades > 1 && ok.count(cd.blade) > 0; };
  }
  // LIGGGHTS: a candidate whose extension it cannot reproduce (the plough
  // pan's bonds, EDEM linear adhesion on a soil-steel pair without one) is
  // refused before any run: an error when --candidates names it, otherwise
  // not applicable, with the export's reason.
  if (deck.engine.liggghts())
    for (auto& c : lib) {
      if (!c.not_applicable.empty() || c.analytic) continue;
      const bool named = std::find(opt.only.begin(), opt.only.end(), c.key) != opt.only.end();
      if (!opt.only.empty() && !named) continue;
      for (const auto& theta : grid_nodes(c)) {
        ModelExtensions e = deck.ext;
        e.idle_torque_Nm = 0;
        c.apply(e, theta);
        const std::string why = sim.liggghts_problem(e);
        if (why.empty()) continue;
        if (named) throw InputError("candidate '" + c.key + "' on engine liggghts: " + why);
        c.not_applicable = "LIGGGHTS 3.8 cannot reproduce it: " + why;
        R.warnings.push_back("candidate '" + c.key + "' left out on engine liggghts: " + why);
        break;
      }
    }
  check_engine_installed(deck.engine);  // after the input checks, before the first run
  std::string note;
  const int workers = engine_workers(deck.engine, opt.workers, std::thread::hardware_concurrency(), &note);
  if (!note.empty()) R.warnings.push_back("workers: " + note);
  RunnerOptions ro;
  ro.workers = workers;
  ro.cache_dir = opt.cache_dir;
  ro.progress = opt.progress;
  ro.reuse_other_builds = opt.reuse_other_builds;
  JobRunner runner(sim.fingerprint(), [&sim](const ParamMap& p) { return sim.run_job(p); }, ro);
  ModelExtensions base_ext = deck.ext;
  const double deck_idle = base_ext.idle_torque_Nm;
  base_ext.idle_torque_Nm = 0;

  RunTable runs(sim, runner);
  for (const auto& cd : conditions) runs.want(cd, base_ext);
  for (auto& c : lib) {
    const bool chosen = opt.only.empty() || std::find(opt.only.begin(), opt.only.end(), c.key) != opt.only.end();
    if (!chosen && c.not_applicable.empty()) c.not_applicable = "not selected (--candidates)";
    if (!c.not_applicable.empty() || c.analytic) continue;
    for (const auto& theta : grid_nodes(c)) {
      ModelExtensions e = base_ext;
      c.apply(e, theta);
      for (const auto& cd : conditions)
        if (c.affects(cd, theta)) runs.want(cd, e);
    }
  }
  log(fmt::format("simulating {} runs ({} conditions, base and candidate levels) on {} worker(s){}", runs.size(), n,
                  workers, deck.engine.liggghts() ? fmt::format(", LIGGGHTS 3.8 np {}", deck.engine.np) : ""));
  runs.run();
  for (const auto& cd : conditions)
    R.base.push_back(with_idle_torque(runs.get(cd, base_ext), deck_idle, cd.rpm, cd.blades));
  R.before = analyse_residuals(data, R.base, opt.alpha);
  std::vector<double> base_sq;
  for (std::size_t i = 0; i < n; ++i) base_sq.push_back(row_squared_error(data.rows[i], R.base[i]));
  R.base_rmse_percent = rms_percent(base_sq);

  // Folds: leave-one-out for small sets, k seeded folds above.
  const int k = opt.folds > 0 ? std::min<int>(opt.folds, static_cast<int>(n)) : (n <= 12 ? static_cast<int>(n) : 10);
  R.folds = k;
  std::vector<int> fold(n);
  {
    std::vector<std::size_t> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    if (k < static_cast<int>(n)) std::shuffle(perm.begin(), perm.end(), std::mt19937_64(opt.seed));
    for (std::size_t j = 0; j < n; ++j) fold[perm[j]] = static_cast<int>(j % k);
  }
  double torque_max = 0;
  for (const auto& r : data.rows)
    for (const auto& [resp, v] : r.value) torque_max = std::max(torque_max, std::abs(v));

  std::vector<std::size_t> all(n);
  std::iota(all.begin(), all.end(), 0);
  for (const auto& c : lib) {
    CandidateResult cr;
    cr.cause = c;
    if (!c.not_applicable.empty()) {
      R.candidates.push_back(cr);
      continue;
    }
    cr.tested = true;
    Model m{&cr.cause, &data.rows, &R.base, &runs, base_ext, deck_idle, 2 * torque_max};
    std::vector<double> sq(n, 0.0);
    cr.heldout_error.assign(n, 0.0);
    for (int f = 0; f < k; ++f) {
      std::vector<std::size_t> train, test;
      for (std::size_t i = 0; i < n; ++i) (fold[i] == f ? test : train).push_back(i);
      const std::vector<double> th = m.fit(train);
      cr.fold_theta.push_back(th);
      for (std::size_t i : test) {
        const ResponseMap p = m.predict(i, th);
        sq[i] = row_squared_error(data.rows[i], p);
        cr.heldout_error[i] = -row_relative_residual(data.rows[i], p);
      }
    }
    cr.heldout_rmse_percent = rms_percent(sq);
    cr.gain = R.base_rmse_percent > 0 ? 1 - cr.heldout_rmse_percent / R.base_rmse_percent : 0;
    std::vector<double> d(n);
    for (std::size_t i = 0; i < n; ++i) d[i] = base_sq[i] - sq[i];
    cr.p = sign_flip_p(d, opt.seed);
    cr.theta = m.fit(all);
    std::vector<double> fsq;
    for (std::size_t i = 0; i < n; ++i) {
      cr.fitted.push_back(m.predict(i, cr.theta));
      fsq.push_back(row_squared_error(data.rows[i], cr.fitted.back()));
    }
    cr.in_sample_rmse_percent = rms_percent(fsq);
    const int ci = c.analytic ? 0 : continuous_index(c);
    if (ci >= 0) {
      const double hi = c.analytic ? 2 * torque_max : c.params[ci].levels.back();
      cr.at_edge = cr.theta[ci] >= hi * (1 - 1e-6);
    }
    R.candidates.push_back(cr);
  }
  // Holm over the tested candidates.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < R.candidates.size(); ++i)
    if (R.candidates[i].tested) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return R.candidates[a].p < R.candidates[b].p; });
  double run = 0;
  for (std::size_t j = 0; j < order.size(); ++j) {
    auto& c = R.candidates[order[j]];
    run = std::max(run, std::min(1.0, double(order.size() - j) * c.p));
    c.p_holm = run;
    c.significant = c.p_holm < opt.alpha && c.gain >= opt.min_gain;
    if (c.significant && (R.named < 0 || c.gain > R.candidates[R.named].gain)) R.named = static_cast<int>(order[j]);
  }
  R.extension = deck.ext;
  if (R.named >= 0) {
    const auto& c = R.candidates[R.named];
    c.cause.apply(R.extension, c.theta);
    R.verdict = fmt::format(
        "{}: held-out relative RMSE {:.1f} % -> {:.1f} % (gain {:.0f} %, one-sided p = {:.3g}, Holm over {} "
        "candidates {:.3g}); fitted {}",
        c.cause.title, R.base_rmse_percent, c.heldout_rmse_percent, 100 * c.gain, c.p, order.size(), c.p_holm,
        theta_text(c.cause, c.theta));
    if (c.at_edge) R.warnings.push_back("the fitted " + theta_text(c.cause, c.theta) +
                                        " is at the upper end of the simulated range: raise its level");
    R.extended_deck = deck_yaml(deck, R.extension,
                                fmt::format("Extended by `biotill diagnose`: {}\nfrom {} against {}", c.cause.title,
                                            deck.source.string(), data.source.string()));
    if (opt.confirm) {
      ModelExtensions e = R.extension;
      const double idle = e.idle_torque_Nm;
      e.idle_torque_Nm = 0;
      RunTable confirm(sim, runner);
      for (const auto& cd : conditions) confirm.want(cd, e);
      log(fmt::format("confirming {}: {} runs of the extended deck", c.cause.title, conditions.size()));
      confirm.run();
      for (const auto& cd : conditions) R.after.push_back(with_idle_torque(confirm.get(cd, e), idle, cd.rpm, cd.blades));
      R.after_analysis = analyse_residuals(data, R.after, opt.alpha);
      std::vector<double> asq;
      for (std::size_t i = 0; i < n; ++i) asq.push_back(row_squared_error(data.rows[i], R.after[i]));
      R.after_rmse_percent = rms_percent(asq);
    }
  } else {
    std::string best;
    double g = -1e300;
    for (const auto& c : R.candidates)
      if (c.tested && c.gain > g) g = c.gain, best = fmt::format("{} (gain {:.0f} %, Holm p = {:.3g})", c.cause.title, 100 * c.gain, c.p_holm);
    if (!R.before.significant)
      R.verdict = fmt::format("no significant discrepancy: relative RMSE {:.1f} %, residuals consistent with noise, "
                              "and no candidate cuts the held-out error significantly{}",
                              R.base_rmse_percent, best.empty() ? "" : "; best " + best);
    else
      R.verdict = fmt::format("a significant discrepancy ({}) that no candidate explains better than noise{}",
                              R.before.findings, best.empty() ? "" : "; best " + best);
    if (n < 8)
      R.warnings.push_back(fmt::format("{} conditions: with fewer than 8 no candidate can reach significance after "
                                       "Holm's adjustment (the smallest one-sided sign-flip p is 1/2^n)", n));
  }
  R.jobs = runner.stats();
  R.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& w : data.warnings) R.warnings.push_back(w);
  return R;
}

}  // namespace biotill::studies
