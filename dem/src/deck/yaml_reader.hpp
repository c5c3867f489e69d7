#pragma once
// Typed, registry-checked access to a yaml-cpp tree (internal). Every error
// is an InputError "file:line: key 'path': what"; values outside a key's
// usual range add a warning.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "biotill/dem/vec3.hpp"

namespace biotill::dem::detail {

/// Where a node sits: the registry path ("materials[].density") and the path
/// shown to the user ("materials[1].density").
struct Where {
  std::string reg, msg;
  Where key(const std::string& k) const {
    return {reg.empty() ? k : reg + "." + k, msg.empty() ? k : msg + "." + k};
  }
  Where item(std::size_t i) const { return {reg + "[]", msg + "[" + std::to_string(i) + "]"}; }
};

class Reader {
 public:
  Reader(std::string file, std::vector<std::string>* warnings) : file_(std::move(file)), warn_(warnings) {}
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const YAML::Node& at, const Where& w, const std::string& what) const;
  void warn(const YAML::Node& at, const Where& w, const std::string& what) const;
  std::string loc(const YAML::Node& at) const;

  /// The node must be a map whose keys are all registered children of w.reg.
  void check_map(const YAML::Node& n, const Where& w) const;
  /// The list under key (empty when absent and not required).
  std::vector<YAML::Node> list(const YAML::Node& map, const Where& parent, const std::string& key) const;
  bool has(const YAML::Node& map, const std::string& key) const { return bool(map[key]); }

  std::optional<double> opt_number(const YAML::Node& map, const Where& parent, const std::string& key) const;
  double number(const YAML::Node& map, const Where& parent, const std::string& key) const;
  std::optional<long> opt_integer(const YAML::Node& map, const Where& parent, const std::string& key) const;
  long integer(const YAML::Node& map, const Where& parent, const std::string& key) const;
  std::string string(const YAML::Node& map, const Where& parent, const std::string& key) const;
  bool boolean(const YAML::Node& map, const Where& parent, const std::string& key) const;
  std::optional<Vec3> opt_vec3(const YAML::Node& map, const Where& parent, const std::string& key) const;
  Vec3 vec3(const YAML::Node& map, const Where& parent, const std::string& key) const;

 private:
  const char* def(const Where& w) const;  // registry default
  void range_check(const YAML::Node& n, const Where& w, double v) const;
  std::string file_;
  std::vector<std::string>* warn_;
};

}  // namespace biotill::dem::detail
