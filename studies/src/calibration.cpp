// The calibration pipeline of calibration.hpp (seed 000 §5: Tables 3-8).
#include "biotill/studies/calibration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "biotill/common/error.hpp"
#include "biotill/doe/json_io.hpp"
#include "biotill/doe/model_terms.hpp"
#include "biotill/doe/optimize.hpp"

namespace biotill::studies {

namespace {

void say(const CalibrationOptions& o, const std::string& m) {
  if (o.log) o.log(m);
}

/// Every study parameter at its screening centre, plus the fixed ones.
ParamMap centre_settings(const StudyParams& s) {
  ParamMap m = s.fixed;
  for (const auto& p : s.parameters) m[p.name] = p.centre();
  return m;
}

double response_of(const ResponseMap& r, const Target& t, const std::string& job) {
  const auto it = r.find(t.response);
  if (it == r.end()) throw InputError(fmt::format("job {}: the test returned no response '{}'", job, t.response));
  if (!std::isfinite(it->second)) throw NumericalError(fmt::format("job {}: {} is not finite", job, t.response));
  return it->second;
}

std::vector<double> run_y(JobRunner& runner, const std::vector<Job>& jobs, const Target& t) {
  const auto r = runner.run(jobs);
  std::vector<double> y;
  for (std::size_t i = 0; i < jobs.size(); ++i) y.push_back(response_of(r[i], t, jobs[i].name));
  return y;
}

Job make_job(const std::string& name, ParamMap settings, int replicate) {
  settings[kReplicateKey] = replicate;
  return Job{name, std::move(settings)};
}

double rel_error(double y, const Target& t) { return 100.0 * (y - t.value) / t.value; }

bool within_bounds(const VirtualTest& test, const ParamMap& m) {
  for (const auto& [k, v] : m)
    if (const ParameterInfo* p = test.parameter(k); p && !p->allowed(v)) return false;
  return true;
}

/// Equal keys and values equal to 1e-12 relative (of the value or, at 0, absolute).
bool same_settings(const ParamMap& a, const ParamMap& b) {
  if (a.size() != b.size()) return false;
  for (auto i = a.begin(), j = b.begin(); i != a.end(); ++i, ++j)
    if (i->first != j->first || std::fabs(i->second - j->second) > 1e-12 * std::max(1.0, std::fabs(i->second)))
      return false;
  return true;
}

}  // namespace

JobRunner make_runner(const VirtualTest& test, RunnerOptions opt) {
  if (!opt.setup.key) opt.setup = test.setup;
  return JobRunner(test.fingerprint, test.run, std::move(opt));
}

ScreeningStage run_screening(const VirtualTest& test, const StudyParams& study, const Target& target,
                             JobRunner& runner, const CalibrationOptions& opt) {
  if (!test.response(target.response))
    throw InputError(fmt::format("target response '{}' is not a response of the {} test", target.response, test.name));
  const int k = static_cast<int>(study.parameters.size());
  int runs = study.pb_runs;
  if (runs == 0) {
    // Smallest design that leaves at least 3 dummy columns for the error (seed 000: 12 runs, 4 dummies).
    for (int n : {12, 20, 24})
      if (n - 1 - k >= 3) {
        runs = n;
        break;
      }
    if (runs == 0) runs = 24;
  }
  if (runs - 1 - k < 1)
    throw InputError(fmt::format("{} parameters leave no dummy column in a {}-run Plackett–Burman design", k, runs));
  std::vector<doe::Factor> factors;
  for (const auto& p : study.parameters) factors.push_back({p.name, p.low, p.high});
  ScreeningStage s;
  s.design = doe::plackett_burman(factors, runs);
  const ParamMap centre = centre_settings(study);
  std::vector<Job> jobs;
  for (Eigen::Index r = 0; r < s.design.runs(); ++r) {
    ParamMap m = centre;
    for (int j = 0; j < k; ++j) m[study.parameters[j].name] = s.design.actual(r, j);
    s.settings.push_back(m);
    jobs.push_back(make_job(fmt::format("pb-{:02d}", r + 1), m, 0));
  }
  say(opt, fmt::format("screening: Plackett–Burman, {} runs, {} parameters + {} dummies", runs, k, runs - 1 - k));
  const auto y = run_y(runner, jobs, target);
  s.y = Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
  std::vector<std::string> names;
  for (const auto& f : s.design.factors) names.push_back(f.name);
  s.screening = doe::screen(s.design.coded, s.y, names, s.design.dummy, opt.alpha);
  // Significant: |t| above the t limit against the dummy error; with no error
  // (a noise-free test, every dummy effect 0) any non-zero effect counts.
  std::vector<int> order(k);
  std::iota(order.begin(), order.end(), 0);
  const auto& e = s.screening.effects;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return std::fabs(e[a].effect) > std::fabs(e[b].effect); });
  double largest = std::fabs(e[order[0]].effect);
  if (s.screening.se_effect > 0) {
    for (int j : order)
      if (std::fabs(e[j].t) > s.screening.t_limit) s.significant.push_back(j);
    s.rule = fmt::format("|t| > t({:.3g}, {:g} df) = {:.4g} against the dummy error", 1 - opt.alpha / 2,
                         s.screening.error_df, s.screening.t_limit);
  } else {
    for (int j : order)
      if (std::fabs(e[j].effect) > 1e-9 * largest) s.significant.push_back(j);
    s.rule = "dummy error is zero (noise-free test): every non-zero effect";
  }
  if (s.significant.empty()) {
    if (!(largest > 0)) throw NumericalError("screening: every effect is zero; the response does not depend on the parameters");
    s.significant.push_back(order[0]);
    s.rule += "; none significant: the largest effect is kept";
  }
  if (static_cast<int>(s.significant.size()) > opt.max_factors) {
    s.significant.resize(opt.max_factors);
    s.rule += fmt::format("; the {} largest kept", opt.max_factors);
  }
  std::string sig;
  for (int j : s.significant) sig += (sig.empty() ? "" : ", ") + study.parameters[j].name;
  say(opt, "screening: significant " + sig);
  return s;
}

CalibrationResult calibrate(const VirtualTest& test, const StudyParams& study, const Target& target,
                            JobRunner& runner, const CalibrationOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const RunnerStats before = runner.stats();
  CalibrationResult res;
  res.test = test.name;
  res.test_description = test.description;
  res.target = target;
  res.study = study;
  RunnerStats last = before;
  auto last_t = t0;
  auto stage_done = [&](const char* name) {
    const auto now = std::chrono::steady_clock::now();
    const RunnerStats& st = runner.stats();
    res.stages.push_back({name, st.computed - last.computed, st.cached - last.cached,
                          std::chrono::duration<double>(now - last_t).count()});
    last = st;
    last_t = now;
  };
  res.screening = run_screening(test, study, target, runner, opt);
  stage_done("screening");
  auto finish = [&]() {
    res.jobs.computed = runner.stats().computed - before.computed;
    res.jobs.cached = runner.stats().cached - before.cached;
    res.jobs.compute_seconds = runner.stats().compute_seconds - before.compute_seconds;
    res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  };
  if (opt.screening_only) return finish();
  const auto& sig = res.screening.significant;
  const int ks = static_cast<int>(sig.size());

  // ---- steepest ascent --------------------------------------------------
  AscentStage& A = res.ascent;
  A.factors = sig;
  std::vector<doe::Factor> sf;
  for (int j : sig) {
    const auto& p = study.parameters[j];
    sf.push_back({p.name, p.low, p.high});
    A.coef.push_back(res.screening.screening.effects[j].effect / 2);
  }
  const double mean = res.screening.y.mean();
  A.descent = mean > target.value;
  const doe::Design path = doe::steepest_ascent(sf, A.coef, opt.ascent_step, opt.ascent_max_steps, A.descent);
  for (int i = 0; i < ks; ++i) A.increment.push_back((path.coded(1, i) - path.coded(0, i)) * sf[i].half_range());
  const ParamMap centre = centre_settings(study);
  auto step_settings = [&](int s) {
    ParamMap m = centre;
    for (int i = 0; i < ks; ++i) m[sf[i].name] = sf[i].to_actual(path.coded(s, i));
    return m;
  };
  const int batch = std::max(1, runner.options().workers);
  say(opt, fmt::format("steepest {}: from the centre (screening mean {:.4g}) toward {} = {:g}",
                       A.descent ? "descent" : "ascent", mean, target.response, target.value));
  int s = 0;
  A.stop_reason = fmt::format("{} steps without passing the target", opt.ascent_max_steps);
  while (s <= opt.ascent_max_steps && !A.crossed) {
    // A batch of consecutive steps in parallel; only those up to the first
    // that passes the target are kept, so the table does not depend on the batch.
    std::vector<Job> jobs;
    std::vector<ParamMap> ms;
    bool bound = false;
    for (int b = 0; b < batch && s + b <= opt.ascent_max_steps; ++b) {
      ParamMap m = step_settings(s + b);
      if (!within_bounds(test, m)) {
        bound = true;
        break;
      }
      ms.push_back(m);
      jobs.push_back(make_job(fmt::format("ascent-{:02d}", s + b), m, 0));
    }
    const auto y = run_y(runner, jobs, target);
    for (std::size_t b = 0; b < y.size(); ++b) {
      A.steps.push_back({s + static_cast<int>(b), ms[b], y[b], rel_error(y[b], target)});
      if ((y[b] - target.value) * (mean - target.value) <= 0) {
        A.crossed = true;
        A.stop_reason = fmt::format("passed the target at step {}", s + b);
        break;
      }
    }
    s += static_cast<int>(jobs.size());
    if (bound && !A.crossed) {
      A.stop_reason = fmt::format("step {} would leave a parameter's physical range", s);
      break;
    }
  }
  if (A.steps.empty()) throw NumericalError("steepest ascent: the centre itself is outside a physical range");
  for (std::size_t i = 1; i < A.steps.size(); ++i)
    if (std::fabs(A.steps[i].y - target.value) < std::fabs(A.steps[A.best].y - target.value)) A.best = int(i);
  if (!A.crossed) res.warnings.push_back("steepest ascent: " + A.stop_reason + "; the CCD is centred on the closest step");
  say(opt, fmt::format("steepest ascent: {}; closest step {} ({:.4g}, {:+.2f} %)", A.stop_reason,
                       A.steps[A.best].step, A.steps[A.best].y, A.steps[A.best].rel_error_percent));
  stage_done("ascent");

  // ---- central composite design ------------------------------------------
  CcdStage& C = res.ccd;
  const double alpha = doe::ccd_alpha(ks, opt.ccd_alpha, opt.ccd_centre);
  std::vector<doe::Factor> cf;
  std::vector<std::string> symbols;
  for (int i = 0; i < ks; ++i) {
    const auto& p = study.parameters[sig[i]];
    const double c = A.steps[A.best].settings.at(p.name);
    // +-1 = one ascent step (seed 000: runs 3 and 5 around run 4), at least a
    // fraction of the screening half-range, and the axial points inside the
    // physical range.
    double h = std::max(std::fabs(A.increment[i]), opt.min_half_range_fraction * p.half_range());
    if (const ParameterInfo* info = test.parameter(p.name)) {
      if (std::isfinite(info->min)) h = std::min(h, 0.999 * (c - info->min) / alpha);
      if (std::isfinite(info->max)) h = std::min(h, 0.999 * (info->max - c) / alpha);
    }
    if (!(h > 0))
      throw NumericalError(fmt::format("CCD: {} = {:g} sits on its physical bound; no room for a design", p.name, c));
    cf.push_back({p.name, c - h, c + h});
    symbols.push_back(p.symbol);
  }
  C.design = doe::central_composite(cf, opt.ccd_alpha, opt.ccd_centre);
  std::vector<Job> jobs;
  int centre_rep = 0;
  for (Eigen::Index r = 0; r < C.design.runs(); ++r) {
    ParamMap m = centre;
    bool at_centre = true;
    for (int i = 0; i < ks; ++i) {
      m[cf[i].name] = C.design.actual(r, i);
      at_centre = at_centre && std::fabs(C.design.coded(r, i)) < 1e-12;
    }
    // Centre replicates differ in their seed (a new bed, new noise): the pure error.
    const int rep = at_centre ? centre_rep++ : 0;
    // A run that is an ascent step up to rounding (the centre; the corners
    // at the increments' signs are the steps before and after) takes the
    // step's exact values, so that its job comes from the cache.
    if (rep == 0)
      for (const auto& st : A.steps)
        if (same_settings(st.settings, m)) m = st.settings;
    C.settings.push_back(m);
    C.replicate.push_back(rep);
    jobs.push_back(make_job(fmt::format("ccd-{:02d}", r + 1), m, rep));
  }
  say(opt, fmt::format("CCD: {} factors, {} runs, alpha = {:.4g}", ks, C.design.runs(), alpha));
  const auto y = run_y(runner, jobs, target);
  stage_done("ccd");
  C.y = Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
  doe::ModelContext ctx;
  ctx.response = target.response;
  ctx.factors = cf;
  ctx.symbols = symbols;
  ctx.model_label = "quadratic";
  const auto terms = doe::model_terms("quadratic", symbols);
  C.full = doe::analyze(C.design.coded, C.y, terms, ctx);
  if (opt.reduce) {
    auto red = doe::backward_eliminate(C.design.coded, C.y, terms, ctx, opt.alpha_out);
    C.model = red.analysis;
    C.removed = red.steps;
  } else {
    C.model = C.full;
  }
  say(opt, fmt::format("response surface: {} terms, R^2 = {:.4f}, adj R^2 = {:.4f}", C.model.p, C.model.r2,
                       C.model.adj_r2));

  // ---- the parameter set that hits the target ----------------------------
  SolutionStage& S = res.solution;
  const doe::ResponseModel rm = doe::response_model(C.model);
  doe::ResponseGoal goal;
  goal.response = target.response;
  goal.goal = doe::Goal::Target;
  goal.target = target.value;
  doe::OptimizeOptions oo;
  oo.seed = opt.seed;
  for (const double radius : {1.0, alpha}) {
    oo.radius = radius;
    const auto best = doe::optimize({rm}, {goal}, cf, oo).best;
    S.coded = best.coded;
    S.predicted = best.predicted.at(0);
    S.radius = radius;
    S.reached = std::fabs(S.predicted - target.value) <= 1e-3 * std::fabs(target.value);
    if (S.reached) break;
  }
  if (!S.reached)
    res.warnings.push_back(fmt::format("the response surface does not reach {} = {:g} inside the +-alpha cube "
                                       "(closest {:.4g}); validating the closest point",
                                       target.response, target.value, S.predicted));
  S.params = centre;
  for (int i = 0; i < ks; ++i) S.params[cf[i].name] = cf[i].to_actual(S.coded[i]);
  say(opt, fmt::format("surface solution: predicted {:.4g} (radius {:.3g})", S.predicted, S.radius));

  // ---- validation ---------------------------------------------------------
  ValidationStage& V = res.validation;
  V.params = S.params;
  V.responses = runner.run({make_job("validation", S.params, 0)}).at(0);
  V.value = response_of(V.responses, target, "validation");
  V.rel_error_percent = rel_error(V.value, target);
  stage_done("validation");
  say(opt, fmt::format("validation: {} = {:.4g} ({:+.2f} % from {:g})", target.response, V.value,
                       V.rel_error_percent, target.value));
  return finish();
}

}  // namespace biotill::studies
