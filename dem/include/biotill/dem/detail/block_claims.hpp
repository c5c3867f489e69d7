#pragma once
// Work distribution for the per-block loops of the force pass: each thread
// owns a contiguous range of blocks and takes them front to back; a thread
// that has finished its own range takes blocks from the back of the others'
// (work stealing). Each thread so writes one contiguous stretch of the
// shared buffers (the pair buffer's scattered j-side records, histories):
// with OpenMP's dynamic schedule the two threads took alternate small chunks
// and wrote into the same cache lines throughout, while a slower core still
// takes fewer blocks here. Which thread runs a block never changes its
// result, so results stay thread-count independent.
#include <atomic>
#include <cstdint>
#include <vector>

namespace biotill::dem::detail {

class BlockClaims {
 public:
  /// Serial, before the threads claim: blocks [0, nblocks) split evenly.
  void reset(int nblocks, int nthreads) {
    if (nthreads < 1) nthreads = 1;
    if (int(ranges_.size()) != nthreads) ranges_ = std::vector<Range>(std::size_t(nthreads));
    for (int t = 0; t < nthreads; ++t) {
      const auto lo = std::uint64_t(std::int64_t(nblocks) * t / nthreads);
      const auto hi = std::uint64_t(std::int64_t(nblocks) * (t + 1) / nthreads);
      ranges_[std::size_t(t)].lohi.store(lo << 32 | hi, std::memory_order_relaxed);
    }
  }
  /// The next block for thread t (its own range first, then the back of the
  /// others'), or -1 when every block is taken.
  int next(int t) {
    const int nt = int(ranges_.size());
    if (nt == 0) return -1;
    if (t >= nt || t < 0) t = 0;
    int b = take(ranges_[std::size_t(t)], true);
    for (int d = 1; b < 0 && d < nt; ++d) b = take(ranges_[std::size_t((t + d) % nt)], false);
    return b;
  }

 private:
  struct alignas(64) Range {  // one cache line each: the owner's claims do not bounce the others'
    std::atomic<std::uint64_t> lohi{0};  // lo << 32 | hi, blocks [lo, hi) left
    Range() = default;
    Range(const Range&) {}  // (vector storage only; reset sets the value)
  };
  static int take(Range& r, bool front) {
    std::uint64_t v = r.lohi.load(std::memory_order_relaxed);
    for (;;) {
      const std::uint64_t lo = v >> 32, hi = v & 0xffffffffu;
      if (lo >= hi) return -1;
      const std::uint64_t nv = front ? (lo + 1) << 32 | hi : lo << 32 | (hi - 1);
      if (r.lohi.compare_exchange_weak(v, nv, std::memory_order_relaxed)) return int(front ? lo : hi - 1);
    }
  }
  std::vector<Range> ranges_;
};

}  // namespace biotill::dem::detail
