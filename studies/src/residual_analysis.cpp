// Error measures and residual structure of a simulation against measured data.
#include "biotill/studies/residual_analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "biotill/common/error.hpp"
#include "biotill/doe/distributions.hpp"

namespace biotill::studies {

namespace {

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

double sd(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / double(v.size() - 1));
}

/// Regularised upper incomplete gamma Q(a, x) (series below a + 1, Lentz
/// continued fraction above; Numerical Recipes §6.2).
double gamma_q(double a, double x) {
  if (x <= 0) return 1.0;
  const double lg = std::lgamma(a);
  if (x < a + 1) {
    double sum = 1.0 / a, term = sum;
    for (int n = 1; n < 1000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::abs(term) < std::abs(sum) * 1e-15) break;
    }
    return 1.0 - sum * std::exp(-x + a * std::log(x) - lg);
  }
  double b = x + 1 - a, c = 1e300, d = 1 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < 1e-300) d = 1e-300;
    c = b + an / c;
    if (std::abs(c) < 1e-300) c = 1e-300;
    d = 1 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1) < 1e-15) break;
  }
  return std::exp(-x + a * std::log(x) - lg) * h;
}

/// Least-squares slope of y on x with its two-sided p-value (n - 2 df).
bool slope_test(const std::vector<double>& x, const std::vector<double>& y, double& slope, double& t, double& p) {
  const std::size_t n = x.size();
  if (n < 3) return false;
  const double mx = mean(x), my = mean(y);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) sxx += (x[i] - mx) * (x[i] - mx), sxy += (x[i] - mx) * (y[i] - my);
  if (!(sxx > 1e-300 * (1 + mx * mx))) return false;
  slope = sxy / sxx;
  double sse = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = y[i] - my - slope * (x[i] - mx);
    sse += e * e;
  }
  const double s2 = sse / double(n - 2);
  if (s2 <= 1e-30 * (1 + my * my)) {  // an exact line
    t = slope == 0 ? 0 : std::copysign(1e12, slope);
    p = slope == 0 ? 1 : 0;
    return true;
  }
  t = slope / std::sqrt(s2 / sxx);
  p = doe::t_two_sided_p(t, double(n - 2));
  return true;
}

/// One-way ANOVA of y over groups: F and p (needs >= 2 groups and n > groups).
bool anova_test(const std::vector<std::string>& g, const std::vector<double>& y, double& f, double& p,
                double& range) {
  std::vector<std::string> names(g);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  const std::size_t k = names.size(), n = y.size();
  if (k < 2 || n <= k) return false;
  const double my = mean(y);
  double ssb = 0, ssw = 0, lo = 1e300, hi = -1e300;
  for (const auto& name : names) {
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i)
      if (g[i] == name) v.push_back(y[i]);
    const double m = mean(v);
    lo = std::min(lo, m), hi = std::max(hi, m);
    ssb += double(v.size()) * (m - my) * (m - my);
    for (double x : v) ssw += (x - m) * (x - m);
  }
  range = hi - lo;
  const double df1 = double(k - 1), df2 = double(n - k);
  if (ssw <= 1e-30) {
    f = ssb > 0 ? 1e12 : 0;
    p = ssb > 0 ? 0 : 1;
    return true;
  }
  f = (ssb / df1) / (ssw / df2);
  p = doe::f_sf(f, df1, df2);
  return true;
}

std::string pct(double x) { return fmt::format("{:+.1f} %", 100 * x); }

}  // namespace

double chi2_sf(double x, double k) {
  if (!(k > 0)) throw InputError("chi-square: degrees of freedom must be > 0");
  return gamma_q(0.5 * k, 0.5 * x);
}

double row_relative_residual(const MeasuredRow& m, const ResponseMap& sim) {
  double s = 0;
  int n = 0;
  for (const auto& [resp, v] : m.value) {
    const auto it = sim.find(resp);
    if (it == sim.end()) continue;
    s += (v - it->second) / v;
    ++n;
  }
  if (n == 0) throw InputError("row on line " + std::to_string(m.line) + ": no simulated response to compare");
  return s / n;
}

ResidualAnalysis analyse_residuals(const MeasuredData& data, const std::vector<ResponseMap>& sim, double alpha) {
  if (sim.size() != data.rows.size()) throw InputError("residuals: one simulated result per measured row needed");
  ResidualAnalysis a;
  const auto& units = response_units();
  for (const auto& resp : data.responses) {
    ErrorStats st;
    st.response = resp;
    st.unit = units.at(resp);
    std::vector<double> diff, rel;
    double chi2 = 0;
    int nsd = 0;
    for (std::size_t i = 0; i < data.rows.size(); ++i) {
      const auto& row = data.rows[i];
      const auto it = row.value.find(resp);
      if (it == row.value.end()) continue;
      const double s = sim[i].at(resp), m = it->second;
      a.rows.push_back({i, resp, m, s, 100 * (s - m) / m});
      diff.push_back(s - m);
      rel.push_back((s - m) / m);
      const auto sd_it = row.sd.find(resp);
      if (sd_it != row.sd.end()) chi2 += (s - m) * (s - m) / (sd_it->second * sd_it->second), ++nsd;
    }
    st.n = diff.size();
    if (st.n == 0) continue;
    st.bias = mean(diff);
    st.mean_rel_error_percent = 100 * mean(rel);
    double sq = 0, rsq = 0, ab = 0;
    for (std::size_t j = 0; j < st.n; ++j) sq += diff[j] * diff[j], rsq += rel[j] * rel[j], ab += std::abs(rel[j]);
    st.rmse = std::sqrt(sq / double(st.n));
    st.rel_rmse_percent = 100 * std::sqrt(rsq / double(st.n));
    st.mean_abs_rel_error_percent = 100 * ab / double(st.n);
    const double s = sd(diff);
    st.ba_mean = st.bias;
    st.ba_lower = st.bias - 1.96 * s;
    st.ba_upper = st.bias + 1.96 * s;
    if (st.n >= 2) {
      if (s > 1e-300) st.bias_p = doe::t_two_sided_p(st.bias / (s / std::sqrt(double(st.n))), double(st.n - 1));
      else st.bias_p = st.bias == 0 ? 1.0 : 0.0;
    }
    if (nsd > 0) st.chi2 = chi2, st.chi2_p = chi2_sf(chi2, nsd);
    a.stats.push_back(st);
  }

  // Structure of r = (measured - simulated) / measured, averaged over the responses of a row.
  std::vector<double> r;
  for (std::size_t i = 0; i < data.rows.size(); ++i) r.push_back(row_relative_residual(data.rows[i], sim[i]));
  const std::size_t n = r.size();
  const double rm = mean(r), rs = sd(r);
  {
    StructureTest t;
    t.kind = "bias";
    t.effect = rm;
    if (n >= 2 && rs > 1e-300) {
      t.statistic = rm / (rs / std::sqrt(double(n)));
      t.p = doe::t_two_sided_p(t.statistic, double(n - 1));
    } else {
      t.p = rm == 0 ? 1 : 0;
    }
    t.text = fmt::format("mean relative shortfall of the simulation {} (t = {:.2f}, p = {:.3g})", pct(rm),
                         t.statistic, t.p);
    a.tests.push_back(t);
  }
  std::vector<double> dev;
  for (double x : r) dev.push_back(std::abs(x - rm));
  auto numeric_factor = [&](const std::string& name, const std::vector<double>& x, const char* unit) {
    std::set<double> distinct(x.begin(), x.end());
    if (distinct.size() < 2) return;
    const double lo = *distinct.begin(), hi = *distinct.rbegin();
    double b = 0, tt = 0, p = 1;
    if (slope_test(x, r, b, tt, p)) {
      StructureTest t{"trend", name, tt, b, p, p, ""};
      t.text = fmt::format("trend against {}: {} over {:g}-{:g} {} (t = {:.2f}, p = {:.3g})", name, pct(b * (hi - lo)),
                           lo, hi, unit, tt, p);
      a.tests.push_back(t);
    }
    if (slope_test(x, dev, b, tt, p)) {
      StructureTest t{"spread", name, tt, b, p, p, ""};
      t.text = fmt::format("spread of the residuals against {}: {} over {:g}-{:g} {} (Glejser t = {:.2f}, p = {:.3g})",
                           name, pct(b * (hi - lo)), lo, hi, unit, tt, p);
      a.tests.push_back(t);
    }
  };
  auto column = [&](auto get) {
    std::vector<double> x;
    for (const auto& row : data.rows) x.push_back(get(row));
    return x;
  };
  numeric_factor("rpm", column([](const MeasuredRow& m) { return m.condition.rpm; }), "rev/min");
  numeric_factor("speed_m_s", column([](const MeasuredRow& m) { return m.condition.speed; }), "m/s");
  numeric_factor("depth_mm", column([](const MeasuredRow& m) { return m.condition.depth_mm; }), "mm");
  numeric_factor("blades", column([](const MeasuredRow& m) { return double(m.condition.blades); }), "blade");
  for (const auto& e : data.extra_columns) {
    std::vector<double> x, rr;
    bool all = true;
    for (const auto& row : data.rows) {
      const auto it = row.extra.find(e);
      if (it == row.extra.end()) all = false;
      else x.push_back(it->second);
    }
    if (all) numeric_factor(e, x, "unit");
  }
  auto group_test = [&](const std::string& name, const std::vector<std::string>& g) {
    double f = 0, p = 1, range = 0;
    if (!anova_test(g, r, f, p, range)) return;
    StructureTest t{"configuration", name, f, range, p, p, ""};
    t.text = fmt::format("dependence on {}: group means differ by {} (F = {:.2f}, p = {:.3g})", name, pct(range), f, p);
    a.tests.push_back(t);
  };
  {
    std::vector<std::string> g, gb;
    for (const auto& row : data.rows)
      g.push_back(row.condition.blade), gb.push_back(std::to_string(row.condition.blades));
    group_test("blade", g);
    group_test("blades", gb);
  }
  if (n >= 8) {
    // Sample skewness g1 with its standard error (normal data: sqrt(6 n (n-1) / ((n-2)(n+1)(n+3)))).
    double m2 = 0, m3 = 0;
    for (double x : r) m2 += (x - rm) * (x - rm), m3 += (x - rm) * (x - rm) * (x - rm);
    m2 /= double(n), m3 /= double(n);
    const double g1 = m2 > 1e-300 ? m3 / std::pow(m2, 1.5) : 0.0;
    const double dn = double(n);
    const double se = std::sqrt(6 * dn * (dn - 1) / ((dn - 2) * (dn + 1) * (dn + 3)));
    StructureTest t{"upper-tail", "", g1 / se, g1, 1 - doe::normal_cdf(g1 / se), 0, ""};
    t.text = fmt::format("upper tail: skewness {:.2f} of the shortfalls (z = {:.2f}, one-sided p = {:.3g})", g1,
                         t.statistic, t.p);
    a.tests.push_back(t);
  }
  for (const auto& st : a.stats)
    if (st.chi2) {
      StructureTest t{"replicate-spread", st.response, *st.chi2, *st.chi2, *st.chi2_p, 0, ""};
      t.text = fmt::format("{}: differences against the replicate spreads chi2 = {:.2f} (p = {:.3g})", st.response,
                           *st.chi2, *st.chi2_p);
      a.tests.push_back(t);
    }
  // Holm's step-down adjustment over the whole family.
  std::vector<std::size_t> order(a.tests.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto x, auto y) { return a.tests[x].p < a.tests[y].p; });
  double run = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    run = std::max(run, std::min(1.0, double(order.size() - k) * a.tests[order[k]].p));
    a.tests[order[k]].p_holm = run;
  }
  std::string found;
  for (const auto& t : a.tests)
    if (t.p_holm < alpha) {
      a.significant = true;
      found += (found.empty() ? "" : "; ") + t.text;
    }
  a.findings = found;
  a.summary = a.significant ? "the residuals show a significant discrepancy: " + found
                            : fmt::format("no significant structure in the residuals (mean shortfall {}, every Holm-adjusted p >= {:g})",
                                          pct(rm), alpha);
  return a;
}

}  // namespace biotill::studies
