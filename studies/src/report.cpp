// Calibration report: markdown tables in the layout of seed 000 Tables 3-8,
// CSVs per stage, plots, the calibrated parameter set and a JSON summary.
#include "biotill/studies/report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include "biotill/common/atomic_write.hpp"
#include "biotill/common/staging_dir.hpp"
#include "biotill/doe/equation.hpp"
#include "biotill/doe/json_io.hpp"
#include "biotill/doe/plots.hpp"
#include "biotill/plot/figure.hpp"

namespace biotill::studies {

namespace {

std::string g(double v, int digits = 6) {
  if (std::isnan(v)) return "";
  return fmt::format("{:.{}g}", v, digits);
}

std::string pvalue(double p) {
  if (std::isnan(p)) return "";
  return p < 1e-4 ? "< 0.0001" : fmt::format("{:.4f}", p);
}

std::string row(const std::vector<std::string>& cells) {
  std::string s = "|";
  for (const auto& c : cells) s += " " + c + " |";
  return s + "\n";
}

std::string table_head(const std::vector<std::string>& cells) {
  std::string s = row(cells) + "|";
  for (std::size_t i = 0; i < cells.size(); ++i) s += " --- |";
  return s + "\n";
}

std::string csv_line(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? "," : "") + cells[i];
  return s + "\n";
}

std::string unit_of(const VirtualTest& t, const std::string& name) {
  const ParameterInfo* p = t.parameter(name);
  return p ? p->unit : "";
}

/// Column name with its unit, e.g. yield_strength_Pa (CSV convention).
std::string col(const VirtualTest& t, const std::string& name) {
  std::string u = unit_of(t, name);
  if (u.empty() || u == "-") return name;
  for (auto& c : u)
    if (c == '/' || c == '^') c = '_';
  return name + "_" + u;
}

const char* role(const CalibrationResult& r, const std::string& name) {
  for (int j : r.screening.significant)
    if (r.study.parameters[j].name == name) return "calibrated";
  if (r.study.fixed.count(name)) return "fixed";
  return "held at the screening centre";
}

void ascent_plot(const CalibrationResult& r, const std::filesystem::path& png) {
  plot::Figure f;
  f.title = fmt::format("steepest {}", r.ascent.descent ? "descent" : "ascent");
  f.xlabel = "step";
  f.ylabel = r.target.response;
  plot::Series s;
  s.style = plot::Style::LinePoints;
  s.label = "simulated";
  for (const auto& st : r.ascent.steps) s.x.push_back(st.step), s.y.push_back(st.y);
  f.series.push_back(s);
  f.refs.push_back({false, r.target.value, fmt::format("target {:g}", r.target.value), plot::Color::Red});
  if (s.x.size() == 1) f.xmin = -0.5, f.xmax = 0.5;
  plot::write_png(f, png);
}

/// One significant factor: the fitted curve over +-alpha with the CCD points.
void curve_plot(const CalibrationResult& r, const std::filesystem::path& png) {
  const auto& C = r.ccd;
  const auto& fct = C.model.ctx.factors[0];
  plot::Figure f;
  f.title = "response surface";
  f.xlabel = fct.name;
  f.ylabel = r.target.response;
  plot::Series fit, pts;
  fit.label = "fitted";
  pts.style = plot::Style::Points;
  pts.label = "CCD runs";
  pts.color = plot::Color::Black;
  for (int i = 0; i <= 60; ++i) {
    const double x = -C.design.alpha + 2 * C.design.alpha * i / 60.0;
    fit.x.push_back(fct.to_actual(x));
    fit.y.push_back(C.model.predict({x}));
  }
  for (Eigen::Index i = 0; i < C.y.size(); ++i) pts.x.push_back(C.design.actual(i, 0)), pts.y.push_back(C.y[i]);
  f.series = {fit, pts};
  f.refs.push_back({false, r.target.value, "target", plot::Color::Red});
  plot::write_png(f, png);
}

/// The ANOVA rows in Design-Expert order: model, terms, residual, lack of fit, pure error, total.
std::vector<std::pair<std::string, doe::AnovaRow>> anova_table(const doe::Analysis& a) {
  std::vector<std::pair<std::string, doe::AnovaRow>> rows{{"Model", a.model}};
  for (const auto& t : a.terms)
    if (!t.term.is_intercept()) rows.emplace_back(t.name, t.anova);
  rows.emplace_back("Residual", a.residual);
  if (a.has_lack_of_fit) rows.emplace_back("Lack of fit", a.lack_of_fit), rows.emplace_back("Pure error", a.pure_error);
  rows.emplace_back("Cor total", a.cor_total);
  return rows;
}

std::string anova_rows(const doe::Analysis& a) {
  std::string s = table_head({"source", "sum of squares", "df", "mean square", "F", "p"});
  for (const auto& [name, x] : anova_table(a)) s += row({name, g(x.ss), g(x.df), g(x.ms), g(x.f, 5), pvalue(x.p)});
  return s;
}

std::string anova_csv(const doe::Analysis& a) {
  std::string s = "source,ss,df,ms,f,p\n";
  for (const auto& [name, x] : anova_table(a))
    s += csv_line({name, g(x.ss, 9), g(x.df), g(x.ms, 9), g(x.f, 9), g(x.p, 9)});
  return s;
}

}  // namespace

std::string calibrated_yaml(const CalibrationResult& r, const VirtualTest& test) {
  std::string s = fmt::format("# biotill calibrate: {} test, target {} = {:g}\n", r.test, r.target.response,
                              r.target.value);
  s += fmt::format("# validation: {} = {:.6g} ({:+.2f} %)\n", r.target.response, r.validation.value,
                   r.validation.rel_error_percent);
  s += "parameters:\n";
  for (const auto& [k, v] : r.solution.params) {
    if (k == kReplicateKey) continue;
    s += fmt::format("  {}: {:.9g}   # {} ({})\n", k, v, unit_of(test, k), role(r, k));
  }
  return s;
}

void write_calibration(const std::filesystem::path& dir, const CalibrationResult& r, const VirtualTest& test) {
  StagingDir stage(dir);
  const auto& P = r.study.parameters;
  const auto& S = r.screening;
  const auto& A = r.ascent;
  const auto& C = r.ccd;
  const std::string resp = r.target.response;
  std::string md = fmt::format("# Calibration of the {} test to {} = {:g}\n\n", r.test, resp, r.target.value);
  md += fmt::format("Test: {}. Parameters: `{}`. Jobs: {} computed, {} from the cache ({:.1f} s of computing); "
                    "wall time {:.1f} s.\n\n",
                    r.test_description, r.study.source, r.jobs.computed, r.jobs.cached, r.jobs.compute_seconds,
                    r.wall_seconds);
  const bool full = !A.steps.empty();
  if (full)
    md += fmt::format("**Result:** validation {} = {:.6g} against the target {:g}: relative error **{:+.2f} %** "
                    "(surface prediction {:.6g}).\n\n",
                    resp, r.validation.value, r.target.value, r.validation.rel_error_percent, r.solution.predicted);
  for (const auto& w : r.warnings) md += "> warning: " + w + "\n\n";

  // Table 3: parameters and levels.
  md += "## 1. Screened parameters and levels (seed 000 Table 3)\n\n";
  md += table_head({"symbol", "parameter", "unit", "low (-1)", "high (+1)"});
  for (const auto& p : P) md += row({p.symbol, p.name, p.unit, g(p.low), g(p.high)});
  const int nd = static_cast<int>(S.design.factors.size()) - static_cast<int>(P.size());
  md += fmt::format("\nDummy (virtual) columns: {}, coded -1/+1.", nd);
  if (!r.study.fixed.empty()) {
    md += " Fixed:";
    for (const auto& [k, v] : r.study.fixed) md += fmt::format(" {} = {:g} {};", k, v, unit_of(test, k));
  }
  md += "\n\n";

  // Table 4: PB design.
  md += fmt::format("## 2. Plackett–Burman design and results (Table 4), {} runs\n\n", S.design.runs());
  std::vector<std::string> head{"run"};
  std::string csv = "run";
  for (std::size_t j = 0; j < S.design.factors.size(); ++j) {
    const bool dummy = S.design.dummy[j];
    head.push_back(dummy ? S.design.factors[j].name : P[j].symbol);
    csv += "," + (dummy ? S.design.factors[j].name + "_coded" : col(test, P[j].name));
  }
  head.push_back(resp);
  csv += "," + resp + "\n";
  md += table_head(head);
  for (Eigen::Index i = 0; i < S.design.runs(); ++i) {
    std::vector<std::string> cells{std::to_string(i + 1)};
    std::vector<std::string> cc{std::to_string(i + 1)};
    for (std::size_t j = 0; j < S.design.factors.size(); ++j) {
      const double v = S.design.dummy[j] ? S.design.coded(i, j) : S.design.actual(i, j);
      cells.push_back(g(v));
      cc.push_back(g(v, 9));
    }
    cells.push_back(g(S.y[i]));
    cc.push_back(g(S.y[i], 9));
    md += row(cells);
    csv += csv_line(cc);
  }
  write_file_atomic(stage.path("screening.csv"), csv);

  // Table 5: effects.
  md += "\n## 3. Effects on " + resp + " (Table 5)\n\n";
  md += table_head({"parameter", "effect", "sum of squares", "contribution %", "t", "p", "rank", "significant"});
  csv = "symbol,parameter,dummy,effect,ss,contribution_percent,t,p,rank,significant,carried\n";
  for (std::size_t j = 0; j < S.screening.effects.size(); ++j) {
    const auto& e = S.screening.effects[j];
    const bool dummy = e.dummy;
    // carried: into ascent and CCD; significant but not carried: beyond --max-factors.
    const bool carried = !dummy && std::find(S.significant.begin(), S.significant.end(), int(j)) != S.significant.end();
    const bool sig = carried || (!dummy && S.screening.se_effect > 0 && std::fabs(e.t) > S.screening.t_limit);
    const std::string label = dummy ? e.name : P[j].symbol + " " + P[j].name;
    md += row({label, g(e.effect), g(e.ss), g(e.contribution, 4), g(e.t, 4), pvalue(e.p),
               dummy ? "" : std::to_string(e.rank), carried ? "yes" : sig ? "yes, held (--max-factors)" : ""});
    csv += csv_line({dummy ? e.name : P[j].symbol, dummy ? "" : P[j].name, dummy ? "1" : "0", g(e.effect, 9),
                     g(e.ss, 9), g(e.contribution, 9), g(e.t, 9), g(e.p, 9), dummy ? "" : std::to_string(e.rank),
                     sig ? "1" : "0", carried ? "1" : "0"});
  }
  write_file_atomic(stage.path("effects.csv"), csv);
  md += fmt::format("\nError from the dummies: MS = {}, df = {:g}, SE(effect) = {}; t limit {}, Bonferroni limit {}. "
                    "Selection: {}.\n\n![Pareto chart](pareto.png)\n\n",
                    g(S.screening.error_ms), S.screening.error_df, g(S.screening.se_effect), g(S.screening.t_limit, 4),
                    g(S.screening.bonferroni_limit, 4), S.rule);
  doe::Screening pareto = S.screening;
  for (std::size_t j = 0; j < P.size(); ++j) pareto.effects[j].name = P[j].symbol;
  if (S.screening.se_effect > 0) doe::write_screening_pareto(pareto, stage.path("pareto.png"));

  nlohmann::json j;
  j["test"] = r.test;
  j["test_description"] = r.test_description;
  j["params_file"] = r.study.source;
  j["target"] = {{"response", resp}, {"value", r.target.value}};
  j["screening"] = doe::screening_to_json(S.screening, resp);
  std::vector<std::string> sig;
  for (int k : S.significant) sig.push_back(P[k].name);
  j["significant"] = sig;
  j["selection_rule"] = S.rule;
  j["jobs"] = {{"computed", r.jobs.computed}, {"cached", r.jobs.cached}, {"compute_seconds", r.jobs.compute_seconds}};
  j["wall_seconds"] = r.wall_seconds;
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& st : r.stages)
    stages.push_back({{"stage", st.stage}, {"computed", st.computed}, {"cached", st.cached}, {"wall_seconds", st.wall_seconds}});
  j["stages"] = stages;
  j["warnings"] = r.warnings;
  j["units"] = {{"parameters", "see calibrated.yaml comments"}, {"relative_error_percent", "%"}, {"seconds", "s"}};
  if (!full) {
    md += "Screening only: the later stages were not run.\n";
    write_file_atomic(stage.path("report.md"), md);
    write_file_atomic(stage.path("summary.json"), j.dump(2) + "\n");
    stage.commit("summary.json");
    return;
  }

  // Table 6: steepest ascent.
  md += fmt::format("## 4. Steepest {} (Table 6)\n\n", A.descent ? "descent" : "ascent");
  std::string inc;
  for (std::size_t i = 0; i < A.factors.size(); ++i)
    inc += fmt::format("{}{} {:+.6g} {}", i ? ", " : "", P[A.factors[i]].symbol, A.increment[i],
                       unit_of(test, P[A.factors[i]].name));
  md += "Increments per step: " + inc + ". Stop: " + A.stop_reason + ".\n\n";
  head = {"step"};
  csv = "step";
  for (int j : A.factors) head.push_back(P[j].symbol), csv += "," + col(test, P[j].name);
  head.push_back(resp), head.push_back("δ %");
  csv += "," + resp + ",relative_error_percent\n";
  md += table_head(head);
  for (std::size_t s = 0; s < A.steps.size(); ++s) {
    const auto& st = A.steps[s];
    std::vector<std::string> cells{std::to_string(st.step) + (int(s) == A.best ? " (best)" : "")};
    std::vector<std::string> cc{std::to_string(st.step)};
    for (int j : A.factors) cells.push_back(g(st.settings.at(P[j].name))), cc.push_back(g(st.settings.at(P[j].name), 9));
    cells.push_back(g(st.y)), cells.push_back(fmt::format("{:+.2f}", st.rel_error_percent));
    cc.push_back(g(st.y, 9)), cc.push_back(g(st.rel_error_percent, 9));
    md += row(cells);
    csv += csv_line(cc);
  }
  write_file_atomic(stage.path("ascent.csv"), csv);
  ascent_plot(r, stage.path("ascent.png"));
  md += "\n![ascent path](ascent.png)\n\n";

  // Table 7: CCD levels.
  const double al = C.design.alpha;
  md += fmt::format("## 5. Central composite design levels (Table 7), alpha = {:.4g}\n\n", al);
  head = {"coded"};
  for (const auto& f : C.model.ctx.factors) head.push_back(f.name + (unit_of(test, f.name) == "-" ? "" : " (" + unit_of(test, f.name) + ")"));
  md += table_head(head);
  for (const double c : {-al, -1.0, 0.0, 1.0, al}) {
    std::vector<std::string> cells{std::fabs(c) == al && al != 1 ? (c < 0 ? "-alpha" : "alpha") : g(c)};
    for (const auto& f : C.model.ctx.factors) cells.push_back(g(f.to_actual(c)));
    md += row(cells);
  }
  // Table S1: CCD runs.
  md += fmt::format("\n## 6. CCD runs (seed 000 Table S1), {} runs\n\n", C.design.runs());
  head = {"run"};
  csv = "run,replicate";
  for (std::size_t i = 0; i < C.model.ctx.factors.size(); ++i) {
    head.push_back(C.model.ctx.symbols[i]);
    csv += "," + col(test, C.model.ctx.factors[i].name);
  }
  for (std::size_t i = 0; i < C.model.ctx.factors.size(); ++i) csv += "," + C.model.ctx.factors[i].name + "_coded";
  head.push_back("replicate"), head.push_back(resp), head.push_back("predicted");
  csv += "," + resp + ",predicted\n";
  md += table_head(head);
  for (Eigen::Index i = 0; i < C.design.runs(); ++i) {
    std::vector<std::string> cells{std::to_string(i + 1)}, cc{std::to_string(i + 1), std::to_string(C.replicate[i])};
    for (Eigen::Index j = 0; j < C.design.coded.cols(); ++j)
      cells.push_back(g(C.design.actual(i, j))), cc.push_back(g(C.design.actual(i, j), 9));
    for (Eigen::Index j = 0; j < C.design.coded.cols(); ++j) cc.push_back(g(C.design.coded(i, j), 9));
    cells.push_back(std::to_string(C.replicate[i])), cells.push_back(g(C.y[i])),
        cells.push_back(g(C.model.runs[i].predicted));
    cc.push_back(g(C.y[i], 9)), cc.push_back(g(C.model.runs[i].predicted, 9));
    md += row(cells);
    csv += csv_line(cc);
  }
  write_file_atomic(stage.path("ccd.csv"), csv);

  // Table 8: ANOVA.
  md += fmt::format("\n## 7. ANOVA of the {}quadratic model (Table 8)\n\n", C.removed.empty() ? "" : "reduced ");
  md += anova_rows(C.model);
  write_file_atomic(stage.path("anova.csv"), anova_csv(C.model));
  md += fmt::format("\nR² = {:.4f}, adj R² = {:.4f}, pred R² = {:.4f}, CV = {:.3g} %, adequate precision = {:.4g}.",
                    C.model.r2, C.model.adj_r2, C.model.pred_r2, C.model.cv_percent, C.model.adeq_precision);
  if (!C.removed.empty()) {
    md += " Removed (backward elimination, p > 0.1):";
    for (const auto& st : C.removed) md += fmt::format(" {} (p = {:.3g});", st.removed, st.p);
  }
  const doe::Polynomial poly = doe::polynomial_from_terms(C.model.model_terms(), C.model.coefficients());
  std::vector<std::string> names;
  for (const auto& f : C.model.ctx.factors) names.push_back(f.name);
  md += "\n\nCoded: `" + doe::format_equation(poly, resp, C.model.ctx.symbols) + "`\n\nActual units: `" +
        doe::format_equation(doe::to_actual_units(poly, C.model.ctx.factors), resp, names) + "`\n\n";
  if (C.model.ctx.factors.size() >= 2) {
    doe::write_contour(C.model, 0, 1, stage.path("contour.png"), {}, al);
    md += fmt::format("![response surface](contour.png) ({} and {} over ±alpha, the others at the CCD centre)\n\n",
                      C.model.ctx.symbols[0], C.model.ctx.symbols[1]);
  } else {
    curve_plot(r, stage.path("contour.png"));
    md += "![response surface](contour.png)\n\n";
  }

  // Solution and validation.
  md += "## 8. Calibrated parameter set\n\n";
  md += table_head({"parameter", "value", "unit", "role"});
  for (const auto& [k, v] : r.solution.params) md += row({k, g(v), unit_of(test, k), role(r, k)});
  md += fmt::format("\nSolved on the surface inside the ±{:.3g} coded cube: predicted {} = {:.6g}{}.\n\n",
                    r.solution.radius, resp, r.solution.predicted, r.solution.reached ? "" : " (target not reached)");
  md += "## 9. Validation\n\n";
  md += table_head({"quantity", "value"});
  md += row({"target " + resp, g(r.target.value)});
  md += row({"surface prediction", g(r.solution.predicted)});
  md += row({"validation run", g(r.validation.value)});
  md += row({"relative error", fmt::format("{:+.2f} %", r.validation.rel_error_percent)});
  for (const auto& [k, v] : r.validation.responses)
    if (k != resp) md += row({k, g(v)});
  md += "\n## Jobs\n\n" + table_head({"stage", "computed", "cached", "wall (s)"});
  for (const auto& st : r.stages)
    md += row({st.stage, std::to_string(st.computed), std::to_string(st.cached), fmt::format("{:.1f}", st.wall_seconds)});
  md += row({"total", std::to_string(r.jobs.computed), std::to_string(r.jobs.cached), fmt::format("{:.1f}", r.wall_seconds)});
  write_file_atomic(stage.path("report.md"), md);
  write_file_atomic(stage.path("calibrated.yaml"), calibrated_yaml(r, test));

  nlohmann::json asc = nlohmann::json::array();
  for (const auto& st : A.steps)
    asc.push_back({{"step", st.step}, {"settings", st.settings}, {"y", st.y}, {"relative_error_percent", st.rel_error_percent}});
  j["ascent"] = {{"descent", A.descent}, {"steps", asc}, {"best_step", A.steps[A.best].step}, {"crossed", A.crossed},
                 {"stop_reason", A.stop_reason}};
  j["ccd"] = {{"runs", C.design.runs()}, {"alpha", al}, {"analysis", doe::analysis_to_json(C.model)}};
  j["solution"] = {{"params", r.solution.params}, {"coded", r.solution.coded}, {"predicted", r.solution.predicted},
                   {"radius", r.solution.radius}, {"reached", r.solution.reached}};
  j["validation"] = {{"value", r.validation.value}, {"relative_error_percent", r.validation.rel_error_percent},
                     {"responses", r.validation.responses}};
  write_file_atomic(stage.path("summary.json"), j.dump(2) + "\n");
  stage.commit("summary.json");
}

}  // namespace biotill::studies
