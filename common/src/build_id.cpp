#include "biotill/common/build_id.hpp"

namespace biotill {

namespace {
std::string& current() {
  static std::string id = detail::compiled_build_id();
  return id;
}
}  // namespace

const std::string& build_id() { return current(); }

const char* git_commit() { return detail::compiled_git_commit(); }

namespace detail {
void override_build_id(const std::string& id) { current() = id.empty() ? compiled_build_id() : id; }
}  // namespace detail

}  // namespace biotill
