// Params-file reader: yaml-cpp with line numbers in every message (as the DEM
// deck reader does, dem/src/deck/yaml_reader.cpp), names checked against the
// virtual test.
#include "biotill/studies/params_file.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "biotill/common/error.hpp"
#include "biotill/common/spelling.hpp"

namespace biotill::studies {

namespace {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  std::string loc(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    return m.line >= 0 ? fmt::format("{}:{}", file_, m.line + 1) : file_;
  }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& what) const {
    throw InputError(fmt::format("{}: key '{}': {}", loc(at), key, what));
  }
  void check_keys(const YAML::Node& map, const std::string& where, const std::vector<std::string>& valid) const {
    if (!map.IsMap()) fail(map, where, "expected a map of keys");
    for (const auto& kv : map) {
      const std::string k = kv.first.Scalar();
      if (std::find(valid.begin(), valid.end(), k) != valid.end()) continue;
      const std::string near = closest_spelling(k, valid);
      std::string list;
      for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
      throw InputError(fmt::format("{}: unknown key '{}{}'{}", loc(kv.first), where.empty() ? "" : where + ".", k,
                                   near.empty() ? " (valid here: " + list + ")" : " (did you mean '" + near + "'?)"));
    }
  }
  double number(const YAML::Node& map, const std::string& key, const std::string& where) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, where + "." + key, "missing (required)");
    return number(n, where + "." + key);
  }
  double number(const YAML::Node& n, const std::string& where) const {
    if (!n.IsScalar()) fail(n, where, "expected a number");
    const std::string s = n.Scalar();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v)) fail(n, where, "'" + s + "' is not a finite number");
    return v;
  }
  std::string string(const YAML::Node& n, const std::string& where) const {
    if (!n.IsScalar()) fail(n, where, "expected a text value");
    return n.Scalar();
  }

 private:
  std::string file_;
};

const ParameterInfo& known_parameter(const Reader& rd, const YAML::Node& at, const std::string& key,
                                     const std::string& name, const VirtualTest& test) {
  if (name == kReplicateKey) rd.fail(at, key, "'replicate' is reserved (the replicate index of a job)");
  if (const ParameterInfo* p = test.parameter(name)) return *p;
  const std::string near = closest_spelling(name, test.parameter_names());
  std::string list;
  for (const auto& n : test.parameter_names()) list += (list.empty() ? "" : ", ") + n;
  rd.fail(at, key,
          fmt::format("unknown parameter '{}' for the {} test{}", name, test.name,
                      near.empty() ? " (valid: " + list + ")" : " (did you mean '" + near + "'?)"));
}

std::string bounds_text(const ParameterInfo& p) {
  return fmt::format("{}{:g}, {:g}{}", p.min_open ? "(" : "[", p.min, p.max, p.max_open ? ")" : "]");
}

}  // namespace

StudyParams parse_params_yaml(const std::string& text, const std::string& source, const VirtualTest& test) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}: YAML syntax error: {}", source, e.mark.line + 1, e.msg));
  }
  const Reader rd(source);
  if (!root || root.IsNull()) throw InputError(source + ": empty params file (expected a 'parameters' list)");
  rd.check_keys(root, "", {"parameters", "fixed", "pb_runs"});
  StudyParams sp;
  sp.source = source;
  const YAML::Node list = root["parameters"];
  if (!list) rd.fail(root, "parameters", "missing (required): a list of {name, low, high, unit}");
  if (!list.IsSequence() || list.size() == 0) rd.fail(list, "parameters", "expected a non-empty list");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    const std::string where = fmt::format("parameters[{}]", i);
    rd.check_keys(e, where, {"name", "low", "high", "unit", "symbol"});
    if (!e["name"]) rd.fail(e, where + ".name", "missing (required)");
    StudyParameter p;
    p.name = rd.string(e["name"], where + ".name");
    const ParameterInfo& info = known_parameter(rd, e["name"], where + ".name", p.name, test);
    if (!seen.insert(p.name).second) rd.fail(e["name"], where + ".name", "parameter '" + p.name + "' listed twice");
    p.low = rd.number(e, "low", where);
    p.high = rd.number(e, "high", where);
    if (!(p.low < p.high))
      rd.fail(e["high"], where + ".high",
              fmt::format("{}: low = {:g} must be below high = {:g}", p.name, p.low, p.high));
    for (const double v : {p.low, p.high})
      if (!info.allowed(v))
        rd.fail(e, where, fmt::format("{} = {:g} {} is outside its physical range {}", p.name, v, info.unit,
                                      bounds_text(info)));
    p.unit = e["unit"] ? rd.string(e["unit"], where + ".unit") : info.unit;
    // A unit slip (kPa for Pa) would silently scale the study: units must match.
    if (p.unit != info.unit)
      rd.fail(e["unit"], where + ".unit",
              fmt::format("{} is in {} for the {} test, not '{}'", p.name, info.unit, test.name, p.unit));
    p.symbol = e["symbol"] ? rd.string(e["symbol"], where + ".symbol") : fmt::format("X{}", i + 1);
    sp.parameters.push_back(p);
  }
  if (const YAML::Node f = root["fixed"]) {
    if (!f.IsMap()) rd.fail(f, "fixed", "expected a map name: value");
    for (const auto& kv : f) {
      const std::string name = kv.first.Scalar();
      const std::string key = "fixed." + name;
      const ParameterInfo& info = known_parameter(rd, kv.first, key, name, test);
      if (seen.count(name)) rd.fail(kv.first, key, "'" + name + "' is both screened and fixed");
      const double v = rd.number(kv.second, key);
      if (!info.allowed(v))
        rd.fail(kv.second, key, fmt::format("{:g} {} is outside its physical range {}", v, info.unit, bounds_text(info)));
      sp.fixed[name] = v;
    }
  }
  if (const YAML::Node r = root["pb_runs"]) {
    const double v = rd.number(r, "pb_runs");
    if (v != 12 && v != 20 && v != 24) rd.fail(r, "pb_runs", fmt::format("{:g}: Plackett–Burman runs are 12, 20 or 24", v));
    sp.pb_runs = static_cast<int>(v);
    if (sp.pb_runs - 1 <= static_cast<int>(sp.parameters.size()))
      rd.fail(r, "pb_runs",
              fmt::format("{} runs leave no dummy column for {} parameters (need runs - 1 > parameters)", sp.pb_runs,
                          sp.parameters.size()));
  } else if (sp.parameters.size() > 23) {
    rd.fail(list, "parameters", fmt::format("{} parameters: at most 22 can be screened (24 runs)", sp.parameters.size()));
  }
  return sp;
}

StudyParams read_params_file(const std::filesystem::path& path, const VirtualTest& test) {
  std::ifstream in(path);
  if (!in) throw InputError("--params: cannot read '" + path.string() + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_params_yaml(ss.str(), path.string(), test);
}

Target parse_target(const std::string& spec, const VirtualTest& test) {
  const auto eq = spec.find('=');
  if (spec.empty()) throw InputError("--target: missing (expected RESPONSE=VALUE, e.g. draft_N=712)");
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
    throw InputError("--target '" + spec + "': expected RESPONSE=VALUE, e.g. draft_N=712");
  Target t;
  t.response = spec.substr(0, eq);
  const std::string val = spec.substr(eq + 1);
  char* end = nullptr;
  t.value = std::strtod(val.c_str(), &end);
  if (*end != '\0' || !std::isfinite(t.value))
    throw InputError("--target '" + spec + "': '" + val + "' is not a finite number");
  if (!test.response(t.response)) {
    const std::string near = closest_spelling(t.response, test.response_names());
    std::string list;
    for (const auto& n : test.response_names()) list += (list.empty() ? "" : ", ") + n;
    throw InputError(fmt::format("--target: unknown response '{}' of the {} test{}", t.response, test.name,
                                 near.empty() ? " (valid: " + list + ")" : " (did you mean '" + near + "'?)"));
  }
  if (t.value == 0) throw InputError("--target '" + spec + "': a zero target has no relative error");
  return t;
}

}  // namespace biotill::studies
