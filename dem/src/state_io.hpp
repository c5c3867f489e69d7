#pragma once
// Internal: the little binary writer/reader behind the checkpoint files
// (Simulation::save_state/load_state, MeshWall state). Values are stored in
// native byte order as raw bytes; the file header records the byte order and
// the sizes of the structs written whole, so a foreign file is rejected
// instead of misread. Every read is bounds-checked.
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "biotill/common/error.hpp"

namespace biotill::dem::detail {

class StateWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>, "raw state values only");
    buf_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void put_vec(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>, "raw state values only");
    put(std::uint64_t(v.size()));
    if (!v.empty()) buf_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  const std::string& bytes() const { return buf_; }

 private:
  std::string buf_;
};

class StateReader {
 public:
  StateReader(const std::string& buf, std::string source) : buf_(buf), source_(std::move(source)) {}

  template <class T>
  T get(const char* what) {
    static_assert(std::is_trivially_copyable_v<T>, "raw state values only");
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, buf_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <class T>
  std::vector<T> get_vec(const char* what) {
    const auto n = get<std::uint64_t>(what);
    if (n > (buf_.size() - pos_) / sizeof(T)) fail(what);
    std::vector<T> v(n);
    if (n) std::memcpy(v.data(), buf_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return v;
  }
  bool at_end() const { return pos_ == buf_.size(); }
  const std::string& source() const { return source_; }
  /// InputError naming the file: the content does not fit this simulation.
  [[noreturn]] void mismatch(const std::string& what) const {
    throw InputError(source_ + ": checkpoint does not match this simulation: " + what);
  }

 private:
  void need(std::size_t n, const char* what) const {
    if (n > buf_.size() - pos_) fail(what);
  }
  [[noreturn]] void fail(const char* what) const {
    throw InputError(source_ + ": checkpoint is truncated or corrupt (reading " + what + " at byte " +
                     std::to_string(pos_) + " of the payload)");
  }
  const std::string& buf_;
  std::string source_;
  std::size_t pos_ = 0;
};

}  // namespace biotill::dem::detail
