// Rebuild-time mesh candidate search: 60 000 particle centres (r = 4 mm, a
// 40 x 40 x 37.5 layer bed) against a 20 000-triangle wavy plate through the
// bed, brute force (every triangle per particle) vs TriangleBins. The query
// cut is r + skin as in Simulation::rebuild (skin 0.2 r). Results:
// docs/BENCHMARKS.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "biotill/dem/triangle_bins.hpp"

using namespace biotill::dem;

namespace {
const double r = 4e-3, cut = 1.2 * r;

std::vector<Vec3> bed() {
  std::vector<Vec3> x;
  const double a = 2 * r;
  for (int k = 0; x.size() < 60000; ++k)
    for (int j = 0; j < 40 && x.size() < 60000; ++j)
      for (int i = 0; i < 40 && x.size() < 60000; ++i) x.push_back({i * a, j * a, k * a});
  return x;
}

std::vector<MeshWall> plate() {  // 100 x 100 squares = 20 000 triangles, z = 0.15 + wave
  const int n = 100;
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> t;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = 0.32 * i / n, y = 0.32 * j / n;
      v.push_back({x, y, 0.15 + 0.02 * std::sin(20 * x) * std::cos(15 * y)});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      t.push_back({a, b, d});
      t.push_back({a, d, c});
    }
  std::vector<MeshWall> m;
  m.emplace_back(v, t, 0);
  return m;
}

void BM_MeshCandidates(benchmark::State& state) {
  const bool binned = state.range(0) != 0;
  const auto x = bed();
  const auto meshes = plate();
  TriangleBins bins;
  std::vector<int> near;
  std::size_t found = 0;
  for (auto _ : state) {
    found = 0;
    if (binned) bins.build(meshes, 2 * cut);  // rebuilt at every neighbour rebuild
    for (const Vec3& p : x) {
      if (binned)
        bins.query(p, cut, near);
      else
        brute_force_near(meshes, p, cut, near);
      found += near.size();
    }
    benchmark::DoNotOptimize(found);
  }
  state.counters["candidates"] = double(found);
  state.counters["particles"] = double(x.size());
  state.counters["triangles"] = double(meshes[0].num_triangles());
}
}  // namespace

BENCHMARK(BM_MeshCandidates)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
