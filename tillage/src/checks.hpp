#pragma once
// Input checks shared by the metrics: each throws InputError naming the
// argument and what is wrong.
#include <cstddef>
#include <string>

namespace biotill::tillage::detail {

void require_nonempty(std::size_t n, const std::string& what);
void require_same_size(std::size_t n_a, const std::string& a, std::size_t n_b, const std::string& b);
void require_positive(double value, const std::string& what);
void require_finite(double value, const std::string& what);

}  // namespace biotill::tillage::detail
