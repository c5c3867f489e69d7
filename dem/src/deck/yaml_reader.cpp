#include "yaml_reader.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "biotill/common/error.hpp"
#include "keys.hpp"

namespace biotill::dem::detail {

namespace {
std::string g(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}
std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}
}  // namespace

std::string Reader::loc(const YAML::Node& at) const {
  const YAML::Mark m = at.Mark();
  return m.line >= 0 ? file_ + ":" + std::to_string(m.line + 1) : file_;
}

void Reader::fail(const YAML::Node& at, const Where& w, const std::string& what) const {
  throw InputError(loc(at) + ": key '" + w.msg + "': " + what);
}

void Reader::warn(const YAML::Node& at, const Where& w, const std::string& what) const {
  warn_->push_back(loc(at) + ": key '" + w.msg + "': " + what);
}

const char* Reader::def(const Where& w) const {
  const DeckKey* k = find_key(w.reg);
  if (!k) throw std::logic_error("deck key not registered: " + w.reg);
  return k->def;
}

void Reader::check_map(const YAML::Node& n, const Where& w) const {
  if (!n.IsMap()) fail(n, w, "expected a map of keys, got " + scalar_text(n));
  for (const auto& kv : n) {
    const std::string k = kv.first.Scalar();
    const std::string reg = w.reg.empty() ? k : w.reg + "." + k;
    if (find_key(reg)) continue;
    const Where kw = w.key(k);
    const std::string near = closest_key(w.reg, k);
    std::string valid;
    for (const auto& c : child_keys(w.reg)) valid += (valid.empty() ? "" : ", ") + c;
    throw InputError(loc(kv.first) + ": unknown key '" + kw.msg + "'" +
                     (near.empty() ? " (valid here: " + valid + ")" : " (did you mean '" + near + "'?)"));
  }
}

std::vector<YAML::Node> Reader::list(const YAML::Node& map, const Where& parent,
                                     const std::string& key) const {
  const Where w = parent.key(key);
  const YAML::Node n = map[key];
  if (!n) {
    if (std::string(def(w)) == "required") fail(map, w, "missing (required)");
    return {};
  }
  if (!n.IsSequence()) fail(n, w, "expected a list, got " + scalar_text(n));
  std::vector<YAML::Node> out;
  for (const auto& e : n) out.push_back(e);
  return out;
}

void Reader::range_check(const YAML::Node& n, const Where& w, double v) const {
  const DeckKey* k = find_key(w.reg);
  if (!k || k->warn_lo > k->warn_hi) return;
  if (v < k->warn_lo || v > k->warn_hi)
    warn(n, w, "value " + g(v) + " " + k->unit + " is outside the usual range " + g(k->warn_lo) + " – " +
                   g(k->warn_hi) + " " + k->unit + " (a unit slip?)");
}

std::optional<double> Reader::opt_number(const YAML::Node& map, const Where& parent,
                                         const std::string& key) const {
  const Where w = parent.key(key);
  const YAML::Node n = map[key];
  if (!n) {
    const std::string d = def(w);
    if (d == "required") fail(map, w, "missing (required)");
    if (d == "-") return std::nullopt;
    return std::strtod(d.c_str(), nullptr);
  }
  double v = 0;
  if (!n.IsScalar()) fail(n, w, "expected a number, got " + scalar_text(n));
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(n, w, "expected a number, got " + scalar_text(n));
  }
  if (!std::isfinite(v)) fail(n, w, "must be finite");
  range_check(n, w, v);
  return v;
}

double Reader::number(const YAML::Node& map, const Where& parent, const std::string& key) const {
  const auto v = opt_number(map, parent, key);
  if (!v) fail(map, parent.key(key), "missing");
  return *v;
}

std::optional<long> Reader::opt_integer(const YAML::Node& map, const Where& parent,
                                        const std::string& key) const {
  const Where w = parent.key(key);
  const YAML::Node n = map[key];
  if (!n) {
    const std::string d = def(w);
    if (d == "required") fail(map, w, "missing (required)");
    if (d == "-") return std::nullopt;
    return std::strtol(d.c_str(), nullptr, 10);
  }
  if (!n.IsScalar()) fail(n, w, "expected an integer, got " + scalar_text(n));
  try {
    return n.as<long>();
  } catch (const YAML::Exception&) {
    fail(n, w, "expected an integer, got " + scalar_text(n));
  }
}

long Reader::integer(const YAML::Node& map, const Where& parent, const std::string& key) const {
  const auto v = opt_integer(map, parent, key);
  if (!v) fail(map, parent.key(key), "missing");
  return *v;
}

std::string Reader::string(const YAML::Node& map, const Where& parent, const std::string& key) const {
  const Where w = parent.key(key);
  const YAML::Node n = map[key];
  if (!n) {
    const std::string d = def(w);
    if (d == "required") fail(map, w, "missing (required)");
    if (d == "-" || d == "\"\"") return "";
    return d;
  }
  if (!n.IsScalar()) fail(n, w, "expected a string, got " + scalar_text(n));
  const std::string v = n.Scalar();
  // Enumerated keys ("a | b | c") accept only their listed names.
  const std::string type = find_key(w.reg)->type;
  if (type.find(" | ") != std::string::npos) {
    const std::string padded = " " + type + " ";
    if (padded.find(" " + v + " ") == std::string::npos)
      fail(n, w, "'" + v + "' is not one of: " + type);
  }
  return v;
}

bool Reader::boolean(const YAML::Node& map, const Where& parent, const std::string& key) const {
  const Where w = parent.key(key);
  const YAML::Node n = map[key];
  if (!n) return std::string(def(w)) == "true";
  if (!n.IsScalar()) fail(n, w, "expected true or false, got " + scalar_text(n));
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(n, w, "expected true or false, got " + scalar_text(n));
  }
}

std::optional<Vec3> Reader::opt_vec3(const YAML::Node& map, const Where& parent,
                                     const std::string& key) const {
  const Where w = parent.key(key);
  if (!map[key]) {
    const std::string d = def(w);
    if (d == "required") fail(map, w, "missing (required)");
    if (d == "-") return std::nullopt;
  }
  // Defaults are written as YAML lists.
  const YAML::Node n = map[key] ? map[key] : YAML::Load(def(w));
  if (!n.IsSequence() || n.size() != 3) fail(n, w, "expected a list of 3 numbers [x, y, z], got " + scalar_text(n));
  double c[3];
  for (int i = 0; i < 3; ++i) {
    try {
      c[i] = n[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(n[i], w, "expected a number, got " + scalar_text(n[i]));
    }
    if (!std::isfinite(c[i])) fail(n[i], w, "must be finite");
  }
  return Vec3{c[0], c[1], c[2]};
}

Vec3 Reader::vec3(const YAML::Node& map, const Where& parent, const std::string& key) const {
  const auto v = opt_vec3(map, parent, key);
  if (!v) fail(map, parent.key(key), "missing");
  return *v;
}

}  // namespace biotill::dem::detail
