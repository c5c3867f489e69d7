// Reader of measured tillage data (docs/diagnose.md "Measured data").
#include "biotill/studies/measured_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include "biotill/common/csv.hpp"
#include "biotill/common/error.hpp"
#include "biotill/common/spelling.hpp"

namespace biotill::studies {

namespace {

const std::vector<std::string> kFactors = {"blade", "rpm", "speed_m_s", "depth_mm", "blades"};
// Unit suffixes accepted on extra factor columns.
const std::vector<std::string> kUnitSuffixes = {"_mm", "_m", "_m_s", "_km_h", "_deg", "_rad", "_s", "_kg", "_g",
                                                "_kPa", "_Pa", "_MPa", "_percent", "_kg_m3", "_rpm", "_count"};
// Units of responses: a column with one of these that is not a known response is refused.
const std::vector<std::string> kResponseUnits = {"_N", "_Nm", "_kW", "_W"};
// Response-like names that lack a unit.
const std::vector<std::string> kUnitless = {"torque", "power", "draft", "force", "vertical", "resistance",
                                            "per_blade_torque", "peak_torque"};

bool ends_with(const std::string& s, const std::string& t) {
  return s.size() > t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cell += '"', ++i;
      else if (c == '"') quoted = false;
      else cell += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(trim(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  out.push_back(trim(cell));
  return out;
}

std::optional<double> number(const std::string& cell, const std::string& at) {
  if (cell.empty()) return std::nullopt;
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(cell, &used);
  } catch (...) {
    used = 0;
  }
  if (used != cell.size() || !std::isfinite(v)) throw InputError(at + ": '" + cell + "' is not a finite number");
  return v;
}

bool has_unit(const std::string& name) {
  return std::any_of(kUnitSuffixes.begin(), kUnitSuffixes.end(), [&](const auto& u) { return ends_with(name, u); });
}

}  // namespace

const std::vector<std::string>& measured_factor_columns() { return kFactors; }

MeasuredData read_measured(const std::filesystem::path& path, const DiagnosisDeck& deck) {
  std::ifstream in(path);
  if (!in) throw InputError("measured file '" + path.string() + "' cannot be opened");
  MeasuredData d;
  d.source = path;
  const std::string file = path.string();
  std::vector<std::string> header;
  std::vector<std::pair<int, std::vector<std::string>>> lines;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      d.comments.push_back(trim(t.substr(1)));
      continue;
    }
    if (header.empty()) header = split_csv_line(t);
    else lines.emplace_back(n, split_csv_line(t));
  }
  if (header.empty()) throw InputError(file + ": no header row (expected e.g. blade,rpm,speed_m_s,depth_mm,blades,torque_Nm)");
  const auto& units = response_units();
  std::vector<std::string> known;
  for (const auto& f : kFactors) known.push_back(f);
  known.push_back("soil");
  for (const auto& [r, u] : units) known.push_back(r), known.push_back(r + "_sd");
  std::set<std::string> seen;
  for (const auto& c : header) {
    const std::string at = fmt::format("{}: column '{}'", file, c);
    if (c.empty()) throw InputError(file + ": the header has an empty column name");
    if (!seen.insert(c).second) throw InputError(at + " appears twice");
    if (std::find(kFactors.begin(), kFactors.end(), c) != kFactors.end()) {
      d.factor_columns.push_back(c);
    } else if (c == "soil") {
    } else if (units.count(c)) {
      d.responses.push_back(c);
    } else if (ends_with(c, "_sd") && units.count(c.substr(0, c.size() - 3))) {
    } else if (std::find(kUnitless.begin(), kUnitless.end(), c) != kUnitless.end() ||
               (ends_with(c, "_sd") &&
                std::find(kUnitless.begin(), kUnitless.end(), c.substr(0, c.size() - 3)) != kUnitless.end())) {
      throw InputError(at + " has no unit: name responses with their unit, e.g. torque_Nm, power_kW, draft_N");
    } else if (has_unit(c) && std::none_of(kResponseUnits.begin(), kResponseUnits.end(),
                                           [&](const auto& u) { return ends_with(c, u) || ends_with(c, u + "_sd"); })) {
      d.extra_columns.push_back(c);  // e.g. width_mm: kept for the residual analysis
    } else {
      const std::string near = closest_spelling(c, known);
      throw InputError(at + " is neither a deck factor (blade, rpm, speed_m_s, depth_mm, blades, soil), a response "
                            "(torque_Nm, per_blade_torque_Nm, power_kW, draft_N, vertical_N, peak_torque_Nm, each "
                            "with an optional _sd) nor a factor with a unit suffix (e.g. width_mm)" +
                       (near.empty() ? "" : "; did you mean '" + near + "'?"));
    }
  }
  for (const auto& c : header)
    if (ends_with(c, "_sd") && units.count(c.substr(0, c.size() - 3)) &&
        std::find(d.responses.begin(), d.responses.end(), c.substr(0, c.size() - 3)) == d.responses.end())
      throw InputError(fmt::format("{}: column '{}' is the spread of '{}', which is not a column", file, c,
                                   c.substr(0, c.size() - 3)));
  if (d.factor_columns.empty())
    throw InputError(file + ": no column matches a deck parameter (blade, rpm, speed_m_s, depth_mm, blades)");
  if (d.responses.empty())
    throw InputError(file + ": no response column (torque_Nm, per_blade_torque_Nm, power_kW, draft_N, vertical_N, "
                            "peak_torque_Nm)");
  auto col = [&](const std::string& name) -> int {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  std::map<std::string, std::vector<int>> defaulted;
  for (const auto& [line, cells] : lines) {
    if (cells.size() != header.size())
      throw InputError(fmt::format("{}:{}: {} cells, the header has {}", file, line, cells.size(), header.size()));
    MeasuredRow r;
    r.line = line;
    auto cell = [&](const std::string& name) { return cells[col(name)]; };
    auto at = [&](const std::string& name) { return fmt::format("{}:{}: column '{}'", file, line, name); };
    auto num_or = [&](const std::string& name, double def) {
      if (col(name) < 0) return def;
      const auto v = number(cell(name), at(name));
      if (!v) defaulted[name].push_back(line);
      return v ? *v : def;
    };
    r.condition.blade = col("blade") >= 0 && !cell("blade").empty() ? cell("blade") : deck.blade;
    if (col("blade") >= 0 && cell("blade").empty()) defaulted["blade"].push_back(line);
    r.condition.rpm = num_or("rpm", deck.rpm);
    r.condition.speed = num_or("speed_m_s", deck.speed);
    r.condition.depth_mm = num_or("depth_mm", deck.depth_mm);
    const double blades = num_or("blades", deck.blades);
    if (!(blades >= 1 && blades == std::floor(blades) && blades <= 100))
      throw InputError(at("blades") + ": " + fmt::format("{:g}", blades) + " is not a whole number of blades >= 1");
    r.condition.blades = static_cast<int>(blades);
    if (!(r.condition.rpm > 0)) throw InputError(at("rpm") + ": must be > 0 rev/min");
    if (!(r.condition.speed > 0)) throw InputError(at("speed_m_s") + ": must be > 0 m/s");
    if (!(r.condition.depth_mm > 0)) throw InputError(at("depth_mm") + ": must be > 0 mm");
    if (col("soil") >= 0 && !cell("soil").empty() && cell("soil") != deck.soil)
      throw InputError(fmt::format("{}: soil '{}' is not the deck's soil '{}' (one diagnosis per soil)", at("soil"),
                                   cell("soil"), deck.soil));
    for (const auto& e : d.extra_columns)
      if (const auto v = number(cell(e), at(e))) r.extra[e] = *v;
    for (const auto& resp : d.responses) {
      if (const auto v = number(cell(resp), at(resp))) r.value[resp] = *v;
      if (col(resp + "_sd") >= 0)
        if (const auto s = number(cell(resp + "_sd"), at(resp + "_sd"))) {
          if (!(*s > 0)) throw InputError(at(resp + "_sd") + ": a spread must be > 0");
          r.sd[resp] = *s;
        }
    }
    if (r.value.empty()) {
      d.warnings.push_back(fmt::format("line {}: no measured value, row skipped", line));
      continue;
    }
    d.rows.push_back(r);
  }
  for (const auto& [name, ls] : defaulted) {
    std::string l;
    for (int x : ls) l += (l.empty() ? "" : ", ") + std::to_string(x);
    d.warnings.push_back(fmt::format("column '{}' empty on line{} {}: the deck's value is used", name,
                                     ls.size() > 1 ? "s" : "", l));
  }
  if (d.rows.size() < 2)
    throw InputError(fmt::format("{}: {} usable row(s); a diagnosis needs at least two conditions (better ten)", file,
                                 d.rows.size()));
  // Duplicate conditions: the same values are merged, different ones refused.
  std::vector<MeasuredRow> unique;
  for (const auto& r : d.rows) {
    auto same = std::find_if(unique.begin(), unique.end(), [&](const MeasuredRow& u) {
      const auto& a = u.condition;
      const auto& b = r.condition;
      return a.blade == b.blade && a.rpm == b.rpm && a.speed == b.speed && a.depth_mm == b.depth_mm &&
             a.blades == b.blades && u.extra == r.extra;
    });
    if (same == unique.end()) {
      unique.push_back(r);
      continue;
    }
    for (const auto& [resp, v] : r.value) {
      const auto it = same->value.find(resp);
      if (it != same->value.end() && it->second != v)
        throw InputError(fmt::format(
            "{}: lines {} and {} are the same condition with different {} ({:g} vs {:g}); give one row per "
            "condition with the mean and the spread in {}_sd",
            file, same->line, r.line, resp, it->second, v, resp));
    }
    d.warnings.push_back(fmt::format("line {} repeats line {} with the same values: merged", r.line, same->line));
  }
  d.rows = unique;
  if (d.rows.size() < 2)
    throw InputError(file + ": only one distinct condition; a diagnosis needs at least two");
  return d;
}

}  // namespace biotill::studies
