#include "biotill/dem/triangle_bins.hpp"

#include <algorithm>
#include <cmath>

#include "biotill/common/error.hpp"

namespace biotill::dem {

namespace {
// Cell index of a coordinate, clamped to [-1, n] before the cast so that far
// away points cannot overflow; floor((v - lo) * inv) is monotone in v, so a
// point of a triangle inside a query box falls in both cell ranges.
int cell_index(double v, double lo, double inv, int n) {
  const double c = std::floor((v - lo) * inv);
  return int(std::clamp(c, -1.0, double(n)));
}
}  // namespace

void TriangleBins::build(const std::vector<MeshWall>& meshes, double cell) {
  if (!(cell > 0) || !std::isfinite(cell))
    throw InputError("triangle bins: cell size " + std::to_string(cell) + " must be > 0 m");
  corner_.clear();
  mesh_.clear();
  local_.clear();
  for (int m = 0; m < int(meshes.size()); ++m) {
    const auto& V = meshes[m].vertices();
    for (int t = 0; t < int(meshes[m].num_triangles()); ++t) {
      const auto& tr = meshes[m].triangle(t);
      for (int k = 0; k < 3; ++k) corner_.push_back(V[tr[k]]);
      mesh_.push_back(m);
      local_.push_back(t);
    }
  }
  const int nt = int(mesh_.size());
  start_.assign(1, 0);
  entry_.clear();
  nx_ = ny_ = nz_ = 0;
  if (nt == 0) return;
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Vec3& c : corner_) {
    if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)))
      throw NumericalError("triangle bins: a mesh vertex is not finite");
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
  }
  lo_ = lo;
  hi_ = hi;
  const double max_cells = 4.0 * nt + 64, max_entries = 8.0 * nt + 1024;
  std::vector<int> box(6 * std::size_t(nt));
  for (;;) {
    inv_ = 1.0 / cell;
    nx_ = int((hi.x - lo.x) * inv_) + 1;
    ny_ = int((hi.y - lo.y) * inv_) + 1;
    nz_ = int((hi.z - lo.z) * inv_) + 1;
    double entries = 0;
    if (double(nx_) * ny_ * nz_ <= max_cells) {
      for (int g = 0; g < nt; ++g) {
        const Vec3 a = corner_[3 * g], b = corner_[3 * g + 1], c = corner_[3 * g + 2];
        int* bx = &box[6 * std::size_t(g)];
        bx[0] = cell_index(std::min({a.x, b.x, c.x}), lo.x, inv_, nx_ - 1);
        bx[1] = cell_index(std::max({a.x, b.x, c.x}), lo.x, inv_, nx_ - 1);
        bx[2] = cell_index(std::min({a.y, b.y, c.y}), lo.y, inv_, ny_ - 1);
        bx[3] = cell_index(std::max({a.y, b.y, c.y}), lo.y, inv_, ny_ - 1);
        bx[4] = cell_index(std::min({a.z, b.z, c.z}), lo.z, inv_, nz_ - 1);
        bx[5] = cell_index(std::max({a.z, b.z, c.z}), lo.z, inv_, nz_ - 1);
        entries += double(bx[1] - bx[0] + 1) * (bx[3] - bx[2] + 1) * (bx[5] - bx[4] + 1);
      }
      if (entries <= max_entries) break;
    }
    cell *= 1.26;
  }
  const std::size_t ncell = std::size_t(nx_) * ny_ * nz_;
  start_.assign(ncell + 1, 0);
  auto each_cell = [&](int g, auto&& fn) {
    const int* bx = &box[6 * std::size_t(g)];
    for (int iz = bx[4]; iz <= bx[5]; ++iz)
      for (int iy = bx[2]; iy <= bx[3]; ++iy)
        for (int ix = bx[0]; ix <= bx[1]; ++ix) fn((std::size_t(iz) * ny_ + iy) * nx_ + ix);
  };
  for (int g = 0; g < nt; ++g) each_cell(g, [&](std::size_t c) { ++start_[c + 1]; });
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
  entry_.resize(start_[ncell]);
  std::vector<int> pos(start_.begin(), start_.end() - 1);
  for (int g = 0; g < nt; ++g) each_cell(g, [&](std::size_t c) { entry_[pos[c]++] = g; });
}

bool TriangleBins::near(int g, Vec3 x, double cut2) const {
  // Same call and arguments as the brute-force search: identical decisions.
  const TriHit h = closest_on_triangle(x, corner_[3 * g], corner_[3 * g + 1], corner_[3 * g + 2], 0.0);
  return h.dist2 < cut2;
}

bool TriangleBins::near_box(Vec3 x, double cut) const {
  if (nx_ == 0) return false;
  const double pad = cut * (1 + 1e-9) + 1e-12;
  return !(x.x + pad < lo_.x || x.x - pad > hi_.x || x.y + pad < lo_.y || x.y - pad > hi_.y ||
           x.z + pad < lo_.z || x.z - pad > hi_.z);
}

void TriangleBins::query(Vec3 x, double cut, std::vector<int>& out) const {
  out.clear();
  // Most particles of a bed are far from every mesh: reject them on the
  // meshes' bounding box before any cell arithmetic.
  if (!near_box(x, cut)) return;
  // Padded box: a triangle passing the exact test by rounding is still found.
  const double pad = cut * (1 + 1e-9) + 1e-12;
  const int x0 = cell_index(x.x - pad, lo_.x, inv_, nx_), x1 = cell_index(x.x + pad, lo_.x, inv_, nx_);
  const int y0 = cell_index(x.y - pad, lo_.y, inv_, ny_), y1 = cell_index(x.y + pad, lo_.y, inv_, ny_);
  const int z0 = cell_index(x.z - pad, lo_.z, inv_, nz_), z1 = cell_index(x.z + pad, lo_.z, inv_, nz_);
  for (int iz = std::max(z0, 0); iz <= std::min(z1, nz_ - 1); ++iz)
    for (int iy = std::max(y0, 0); iy <= std::min(y1, ny_ - 1); ++iy)
      for (int ix = std::max(x0, 0); ix <= std::min(x1, nx_ - 1); ++ix) {
        const std::size_t c = (std::size_t(iz) * ny_ + iy) * nx_ + ix;
        out.insert(out.end(), entry_.begin() + start_[c], entry_.begin() + start_[c + 1]);
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  const double cut2 = cut * cut;
  out.erase(std::remove_if(out.begin(), out.end(), [&](int g) { return !near(g, x, cut2); }), out.end());
}

std::size_t TriangleBins::bytes() const {
  return corner_.size() * sizeof(Vec3) + (mesh_.size() + local_.size() + start_.size() + entry_.size()) * sizeof(int);
}

void brute_force_near(const std::vector<MeshWall>& meshes, Vec3 x, double cut, std::vector<int>& out) {
  out.clear();
  int g = 0;
  for (const auto& mw : meshes) {
    const auto& V = mw.vertices();
    for (int t = 0; t < int(mw.num_triangles()); ++t, ++g) {
      const auto& tr = mw.triangle(t);
      const TriHit h = closest_on_triangle(x, V[tr[0]], V[tr[1]], V[tr[2]], 0.0);
      if (h.dist2 < cut * cut) out.push_back(g);
    }
  }
}

}  // namespace biotill::dem
