#include "checks.hpp"

#include <cmath>

#include <fmt/format.h>

#include "biotill/common/error.hpp"

namespace biotill::tillage::detail {

void require_nonempty(std::size_t n, const std::string& what) {
  if (n == 0) throw InputError(fmt::format("{} is empty", what));
}

void require_same_size(std::size_t n_a, const std::string& a, std::size_t n_b, const std::string& b) {
  if (n_a != n_b)
    throw InputError(fmt::format("{} has {} entries but {} has {}; they must match", a, n_a, b, n_b));
}

void require_positive(double value, const std::string& what) {
  if (!(value > 0) || !std::isfinite(value))
    throw InputError(fmt::format("{} must be a finite number > 0, got {}", what, value));
}

void require_finite(double value, const std::string& what) {
  if (!std::isfinite(value)) throw InputError(fmt::format("{} must be finite, got {}", what, value));
}

}  // namespace biotill::tillage::detail
