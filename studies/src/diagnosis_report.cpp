// Report, tables and plots of a diagnosis.
#include "biotill/studies/diagnosis_report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "biotill/common/atomic_write.hpp"
#include "biotill/common/error.hpp"
#include "biotill/common/staging_dir.hpp"
#include "biotill/plot/figure.hpp"

namespace biotill::studies {

namespace {

std::string g(double v) { return fmt::format("{:.4g}", v); }

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

std::vector<std::pair<std::string, std::vector<double>>> numeric_factors(const MeasuredData& d) {
  std::vector<std::pair<std::string, std::vector<double>>> out;
  auto add = [&](const std::string& name, auto get) {
    std::vector<double> x;
    for (const auto& r : d.rows) x.push_back(get(r));
    if (std::set<double>(x.begin(), x.end()).size() >= 2) out.emplace_back(name, x);
  };
  add("rpm", [](const MeasuredRow& r) { return r.condition.rpm; });
  add("speed_m_s", [](const MeasuredRow& r) { return r.condition.speed; });
  add("depth_mm", [](const MeasuredRow& r) { return r.condition.depth_mm; });
  add("blades", [](const MeasuredRow& r) { return double(r.condition.blades); });
  for (const auto& e : d.extra_columns) {
    bool all = true;
    for (const auto& r : d.rows) all = all && r.extra.count(e);
    if (all) add(e, [&](const MeasuredRow& r) { return r.extra.at(e); });
  }
  return out;
}

std::string stats_table(const ResidualAnalysis& a) {
  std::ostringstream o;
  o << "| response | n | mean error % | mean abs error % | RMS error % | RMSE | bias | Bland–Altman limits | chi2 (p) |\n"
       "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& s : a.stats)
    o << fmt::format("| {} | {} | {:+.2f} | {:.2f} | {:.2f} | {} {} | {:+.4g} {} (p = {:.3g}) | {:.4g} … {:.4g} {} | {} |\n",
                     s.response, s.n, s.mean_rel_error_percent, s.mean_abs_rel_error_percent, s.rel_rmse_percent,
                     g(s.rmse), s.unit, s.bias, s.unit, s.bias_p, s.ba_lower, s.ba_upper, s.unit,
                     s.chi2 ? fmt::format("{:.3g} ({:.3g})", *s.chi2, *s.chi2_p) : "–");
  return o.str();
}

void plot_measured_vs_simulated(const DiagnosisResult& r, const std::string& resp, const std::filesystem::path& path) {
  plot::Figure f;
  f.title = "Measured vs simulated " + resp;
  f.xlabel = "measured " + resp;
  f.ylabel = "simulated " + resp;
  plot::Series before{{}, {}, "base deck", plot::Style::Points, plot::Color::Red, 2}, after{{}, {}, "extended deck", plot::Style::Points, plot::Color::Blue, 2};
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < r.data.rows.size(); ++i) {
    const auto it = r.data.rows[i].value.find(resp);
    if (it == r.data.rows[i].value.end()) continue;
    before.x.push_back(it->second), before.y.push_back(r.base[i].at(resp));
    lo = std::min({lo, it->second, r.base[i].at(resp)}), hi = std::max({hi, it->second, r.base[i].at(resp)});
    if (!r.after.empty()) {
      after.x.push_back(it->second), after.y.push_back(r.after[i].at(resp));
      lo = std::min(lo, r.after[i].at(resp)), hi = std::max(hi, r.after[i].at(resp));
    }
  }
  if (before.x.empty()) return;
  const double pad = 0.05 * (hi - lo + 1e-9 * (1 + std::abs(hi)));
  f.series.push_back({{lo - pad, hi + pad}, {lo - pad, hi + pad}, "1:1", plot::Style::Line, plot::Color::Gray, 1});
  f.series.push_back(before);
  if (!after.x.empty()) f.series.push_back(after);
  f.equal_aspect = false;
  plot::write_png(f, path);
}

void plot_residuals(const DiagnosisResult& r, const std::string& name, const std::vector<double>& x,
                    const std::filesystem::path& path) {
  plot::Figure f;
  f.title = "Relative shortfall of the simulation vs " + name;
  f.xlabel = name;
  f.ylabel = "(measured - simulated) / measured, %";
  plot::Series b{{}, {}, "base deck", plot::Style::Points, plot::Color::Red, 2}, a{{}, {}, "extended deck", plot::Style::Points, plot::Color::Blue, 2};
  for (std::size_t i = 0; i < r.data.rows.size(); ++i) {
    b.x.push_back(x[i]), b.y.push_back(100 * row_relative_residual(r.data.rows[i], r.base[i]));
    if (!r.after.empty()) a.x.push_back(x[i]), a.y.push_back(100 * row_relative_residual(r.data.rows[i], r.after[i]));
  }
  f.series.push_back(b);
  if (!a.x.empty()) f.series.push_back(a);
  f.refs.push_back({false, 0.0, "", plot::Color::Gray});
  plot::write_png(f, path);
}

void plot_bland_altman(const DiagnosisResult& r, const std::string& resp, const std::filesystem::path& path) {
  const auto st = std::find_if(r.before.stats.begin(), r.before.stats.end(), [&](const ErrorStats& s) { return s.response == resp; });
  if (st == r.before.stats.end() || st->n < 2) return;
  plot::Figure f;
  f.title = "Bland-Altman, " + resp + " (base deck)";
  f.xlabel = "mean of measured and simulated, " + st->unit;
  f.ylabel = "simulated - measured, " + st->unit;
  plot::Series s{{}, {}, "", plot::Style::Points, plot::Color::Red, 2};
  for (std::size_t i = 0; i < r.data.rows.size(); ++i) {
    const auto it = r.data.rows[i].value.find(resp);
    if (it == r.data.rows[i].value.end()) continue;
    const double sim = r.base[i].at(resp);
    s.x.push_back(0.5 * (sim + it->second)), s.y.push_back(sim - it->second);
  }
  f.series.push_back(s);
  f.refs = {{false, st->ba_mean, "mean", plot::Color::Blue},
            {false, st->ba_lower, "-1.96 sd", plot::Color::Gray},
            {false, st->ba_upper, "+1.96 sd", plot::Color::Gray}};
  plot::write_png(f, path);
}

void plot_candidates(const DiagnosisResult& r, const std::filesystem::path& path) {
  plot::BarChart c;
  c.title = "Held-out relative RMS error per candidate cause";
  c.xlabel = "held-out RMS relative error, %";
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const auto& k = r.candidates[i];
    if (!k.tested) continue;
    c.labels.push_back(k.cause.key);
    c.values.push_back(k.heldout_rmse_percent);
    c.colors.push_back(static_cast<int>(i) == r.named ? plot::Color::Green
                                                      : (k.significant ? plot::Color::Blue : plot::Color::Gray));
  }
  if (c.labels.empty()) return;
  c.refs.push_back({true, r.base_rmse_percent, "base deck", plot::Color::Red});
  plot::write_png(c, path);
}

std::string param_text(const CandidateResult& c) {
  if (!c.tested) return "–";
  std::string s;
  for (std::size_t k = 0; k < c.cause.params.size(); ++k)
    s += fmt::format("{}{} = {:.4g} {}", s.empty() ? "" : ", ", c.cause.params[k].key, c.theta[k], c.cause.params[k].unit);
  return s.empty() ? "none" : s;
}

}  // namespace

std::string diagnosis_headline(const DiagnosisResult& r) {
  std::string errs;
  for (const auto& s : r.before.stats)
    errs += fmt::format("{}{}: mean error {:+.1f} %, RMSE {} {}", errs.empty() ? "" : "; ", s.response,
                        s.mean_rel_error_percent, g(s.rmse), s.unit);
  std::string second = "cause: " + r.verdict;
  if (r.named >= 0 && r.after_analysis)
    second += fmt::format("; confirmed by fresh runs: RMS error {:.1f} % -> {:.1f} %", r.base_rmse_percent,
                          r.after_rmse_percent);
  return fmt::format("simulation vs measured ({} conditions): {}\n{}", r.data.rows.size(), errs, second);
}

std::vector<std::filesystem::path> write_diagnosis(const std::filesystem::path& dir, const DiagnosisResult& r) {
  StagingDir stage(dir);
  std::vector<std::filesystem::path> files;
  const auto& d = r.data;
  const bool after = !r.after.empty();
  // errors.csv
  {
    std::ostringstream o;
    o << "# biotill diagnose: measured vs simulated per condition; relative error = (simulated - measured) / measured\n"
         "line,blade,rpm,speed_m_s,depth_mm,blades,response,unit,measured,measured_sd,simulated,rel_error_percent";
    if (after) o << ",simulated_extended,rel_error_extended_percent";
    o << "\n";
    for (std::size_t i = 0; i < d.rows.size(); ++i) {
      const auto& row = d.rows[i];
      for (const auto& [resp, v] : row.value) {
        const double s = r.base[i].at(resp);
        o << fmt::format("{},{},{:g},{:g},{:g},{},{},{},{:.9g},{},{:.9g},{:.6g}", row.line, csv_text(row.condition.blade),
                         row.condition.rpm, row.condition.speed, row.condition.depth_mm, row.condition.blades, resp,
                         response_units().at(resp), v, row.sd.count(resp) ? fmt::format("{:.9g}", row.sd.at(resp)) : "",
                         s, 100 * (s - v) / v);
        if (after) o << fmt::format(",{:.9g},{:.6g}", r.after[i].at(resp), 100 * (r.after[i].at(resp) - v) / v);
        o << "\n";
      }
    }
    write_file_atomic(stage.path("errors.csv"), o.str());
    files.push_back("errors.csv");
  }
  // residual_tests.csv
  {
    std::ostringstream o;
    o << "model,kind,factor,statistic,effect,p,p_holm,finding\n";
    auto put = [&](const char* model, const ResidualAnalysis& a) {
      for (const auto& t : a.tests)
        o << fmt::format("{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{}\n", model, t.kind, t.factor, t.statistic, t.effect, t.p,
                         t.p_holm, csv_text(t.text));
    };
    put("base", r.before);
    if (r.after_analysis) put("extended", *r.after_analysis);
    write_file_atomic(stage.path("residual_tests.csv"), o.str());
    files.push_back("residual_tests.csv");
  }
  // candidates.csv
  {
    std::ostringstream o;
    o << "candidate,title,tested,parameters,heldout_rms_error_percent,in_sample_rms_error_percent,gain_percent,p,p_holm,"
         "significant,named,not_applicable\n";
    for (std::size_t i = 0; i < r.candidates.size(); ++i) {
      const auto& c = r.candidates[i];
      o << fmt::format("{},{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},{},{}\n", c.cause.key, csv_text(c.cause.title),
                       c.tested ? 1 : 0, csv_text(param_text(c)), c.heldout_rmse_percent, c.in_sample_rmse_percent,
                       100 * c.gain, c.p, c.p_holm, c.significant ? 1 : 0, static_cast<int>(i) == r.named ? 1 : 0,
                       csv_text(c.cause.not_applicable));
    }
    write_file_atomic(stage.path("candidates.csv"), o.str());
    files.push_back("candidates.csv");
  }
  // plots
  std::vector<std::string> plots;
  auto try_plot = [&](const std::string& name, auto fn) {
    fn(stage.path(name));
    if (std::filesystem::exists(stage.path(name))) plots.push_back(name), files.push_back(name);
  };
  for (const auto& resp : d.responses) {
    try_plot("measured_vs_simulated_" + resp + ".png", [&](const auto& p) { plot_measured_vs_simulated(r, resp, p); });
    try_plot("bland_altman_" + resp + ".png", [&](const auto& p) { plot_bland_altman(r, resp, p); });
  }
  for (const auto& [name, x] : numeric_factors(d))
    try_plot("residuals_vs_" + name + ".png", [&, n = name, xs = x](const auto& p) { plot_residuals(r, n, xs, p); });
  try_plot("candidates.png", [&](const auto& p) { plot_candidates(r, p); });
  // extended deck
  if (!r.extended_deck.empty()) {
    write_file_atomic(stage.path("extended.yaml"), r.extended_deck);
    files.push_back("extended.yaml");
  }
  // report.md
  {
    std::ostringstream o;
    o << "# Diagnosis: " << d.source.filename().string() << "\n\n```\n" << diagnosis_headline(r) << "\n```\n\n";
    o << fmt::format("Measured data `{}` ({} conditions, responses {}), base deck `{}`. Relative error = "
                     "(simulated − measured) / measured; shortfall = −error.\n\n",
                     d.source.string(), d.rows.size(), fmt::join(d.responses, ", "), r.deck_source.string());
    if (!d.comments.empty()) {
      o << "Provenance (the data file's comments):\n\n";
      for (std::size_t i = 0; i < std::min<std::size_t>(8, d.comments.size()); ++i) o << "> " << d.comments[i] << "\n";
      o << "\n";
    }
    o << "## Base deck\n\n```yaml\n" << r.deck_text << (r.deck_text.empty() || r.deck_text.back() == '\n' ? "" : "\n")
      << "```\n\n## Error of the base deck\n\n" << stats_table(r.before) << "\n";
    o << "| line | blade | rpm | speed m/s | depth mm | blades | response | measured | simulated | error % |"
      << (after ? " extended | error % |" : "") << "\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
      << (after ? " --- | --- |" : "") << "\n";
    for (const auto& e : r.before.rows) {
      const auto& row = d.rows[e.row];
      o << fmt::format("| {} | {} | {:g} | {:g} | {:g} | {} | {} | {} | {} | {:+.2f} |", row.line, row.condition.blade,
                       row.condition.rpm, row.condition.speed, row.condition.depth_mm, row.condition.blades, e.response,
                       g(e.measured), g(e.simulated), e.rel_error_percent);
      if (after) {
        const double s = r.after[e.row].at(e.response);
        o << fmt::format(" {} | {:+.2f} |", g(s), 100 * (s - e.measured) / e.measured);
      }
      o << "\n";
    }
    o << "\n## Structure of the residuals\n\n" << r.before.summary << ".\n\n| test | factor | statistic | p | Holm p | finding |\n"
      << "| --- | --- | --- | --- | --- | --- |\n";
    for (const auto& t : r.before.tests)
      o << fmt::format("| {} | {} | {:.3g} | {:.3g} | {:.3g} | {} |\n", t.kind, t.factor, t.statistic, t.p, t.p_holm, t.text);
    o << fmt::format("\n## Candidate causes\n\nEach is fitted on the training rows of every fold ({} folds{}) and "
                     "predicts the held-out rows; the gain is the fall of the held-out RMS relative error from the base "
                     "deck's {:.2f} %, its p the one-sided sign-flip test on the rows' squared errors, Holm-adjusted.\n\n",
                     r.folds, r.folds == static_cast<int>(d.rows.size()) ? ", leave-one-out" : "", r.base_rmse_percent);
    o << "| cause | fitted on all rows | held-out RMS % | gain % | p | Holm p | verdict |\n| --- | --- | --- | --- | --- | --- | --- |\n";
    for (std::size_t i = 0; i < r.candidates.size(); ++i) {
      const auto& c = r.candidates[i];
      if (!c.tested) continue;
      o << fmt::format("| {} | {}{} | {:.2f} | {:+.1f} | {:.3g} | {:.3g} | {} |\n", c.cause.title, param_text(c),
                       c.at_edge ? " (edge)" : "", c.heldout_rmse_percent, 100 * c.gain, c.p, c.p_holm,
                       static_cast<int>(i) == r.named ? "**named**" : (c.significant ? "significant" : "not significant"));
    }
    o << "\nSignatures:\n\n";
    for (const auto& c : r.candidates)
      o << "- **" << c.cause.title << "** (`" << c.cause.key << "`): " << c.cause.signature
        << (c.cause.not_applicable.empty() ? "" : " — not tested: " + c.cause.not_applicable) << "\n";
    o << "\n## Verdict\n\n" << r.verdict << ".\n\n";
    if (r.after_analysis) {
      o << "## The extended deck (fresh runs at the fitted parameters)\n\n`extended.yaml`:\n\n```yaml\n" << r.extended_deck
        << "```\n\n" << stats_table(*r.after_analysis) << "\n"
        << fmt::format("RMS relative error {:.2f} % (base) -> {:.2f} % (extended, all rows, in sample); held-out "
                       "(cross-validated) {:.2f} %.\n\n",
                       r.base_rmse_percent, r.after_rmse_percent, r.candidates[r.named].heldout_rmse_percent)
        << r.after_analysis->summary << ".\n\n";
    }
    if (!r.warnings.empty()) {
      o << "## Warnings\n\n";
      for (const auto& w : r.warnings) o << "- " << w << "\n";
      o << "\n";
    }
    o << fmt::format("## Runs\n\n{} simulations computed, {} from the cache, {:.0f} s of simulation, {:.0f} s wall.\n\n",
                     r.jobs.computed, r.jobs.cached, r.jobs.compute_seconds, r.wall_seconds);
    o << "## Plots\n\n";
    for (const auto& p : plots) o << "![" << p << "](" << p << ")\n";
    write_file_atomic(stage.path("report.md"), o.str());
    files.push_back("report.md");
  }
  // summary.json (last: a complete folder has it)
  {
    nlohmann::json j;
    j["measured"] = d.source.string();
    j["conditions"] = d.rows.size();
    j["responses"] = d.responses;
    j["base_rms_error_percent"] = r.base_rmse_percent;
    j["folds"] = r.folds;
    nlohmann::json st = nlohmann::json::array();
    for (const auto& s : r.before.stats)
      st.push_back({{"response", s.response}, {"unit", s.unit}, {"n", s.n}, {"mean_error_percent", s.mean_rel_error_percent},
                    {"mean_abs_error_percent", s.mean_abs_rel_error_percent}, {"rmse", s.rmse}, {"bias", s.bias},
                    {"bias_p", s.bias_p}, {"bland_altman", {s.ba_lower, s.ba_upper}}});
    j["base_errors"] = st;
    j["residuals_significant"] = r.before.significant;
    nlohmann::json tests = nlohmann::json::array();
    for (const auto& t : r.before.tests)
      tests.push_back({{"kind", t.kind}, {"factor", t.factor}, {"statistic", t.statistic}, {"p", t.p}, {"p_holm", t.p_holm}});
    j["residual_tests"] = tests;
    nlohmann::json cands = nlohmann::json::array();
    for (const auto& c : r.candidates) {
      nlohmann::json x{{"key", c.cause.key}, {"tested", c.tested}, {"not_applicable", c.cause.not_applicable}};
      if (c.tested) {
        nlohmann::json th;
        for (std::size_t k = 0; k < c.cause.params.size(); ++k) th[c.cause.params[k].key] = c.theta[k];
        x.update({{"parameters", th}, {"heldout_rms_error_percent", c.heldout_rmse_percent}, {"gain", c.gain},
                  {"p", c.p}, {"p_holm", c.p_holm}, {"significant", c.significant}, {"at_edge", c.at_edge}});
      }
      cands.push_back(x);
    }
    j["candidates"] = cands;
    j["named"] = r.named >= 0 ? nlohmann::json(r.candidates[r.named].cause.key) : nlohmann::json(nullptr);
    j["verdict"] = r.verdict;
    if (r.after_analysis) j["extended_rms_error_percent"] = r.after_rmse_percent;
    j["jobs"] = {{"computed", r.jobs.computed}, {"cached", r.jobs.cached}, {"compute_seconds", r.jobs.compute_seconds}};
    j["wall_seconds"] = r.wall_seconds;
    j["warnings"] = r.warnings;
    j["units"] = "responses in their column units (N m, kW, N); errors in percent of the measured value";
    write_file_atomic(stage.path("summary.json"), j.dump(2) + "\n");
    files.push_back("summary.json");
  }
  stage.commit("summary.json");
  return files;
}

}  // namespace biotill::studies
