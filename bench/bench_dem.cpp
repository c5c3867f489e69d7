// DEM engine throughput: particle-steps per second for a settled-ish bed of
// r = 4 mm spheres in a box, Hertz-Mindlin + SJKR cohesion + EPSD2 rolling,
// soil parameters of seed 000 Table 2. Results: docs/BENCHMARKS_dem.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

#include "biotill/dem/simulation.hpp"
#include "biotill/dem/timestep.hpp"
#include "seed000_soil.hpp"

using namespace biotill::dem;

namespace {
std::unique_ptr<Simulation> make_bed(int n, int threads) {
  const double r = 4e-3;
  const Material soil = bench_dem::seed000_soil();
  const double nu = soil.poisson_ratio;
  const ContactModelSpec s = bench_dem::seed000_soil_law();
  SimulationConfig c;
  c.dt = rayleigh_time_step(r, soil.density, soil.youngs_modulus, nu, 0.2);
  c.threads = threads;
  auto sim = std::make_unique<Simulation>(ContactTable({soil}, s), c);
  // Jittered simple-cubic packing with slight overlaps (~6 contacts each).
  const int nx = 40, ny = 40, nz = (n + nx * ny - 1) / (nx * ny);
  const double a = 2 * r * 0.998;
  sim->add_box({-a / 2, -a / 2, -a / 2}, {nx * a - a / 2, ny * a - a / 2, 2 * nz * a}, 0);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  int k = 0;
  for (int iz = 0; iz < nz && k < n; ++iz)
    for (int iy = 0; iy < ny && k < n; ++iy)
      for (int ix = 0; ix < nx && k < n; ++ix, ++k)
        sim->add_sphere({ix * a + 2e-5 * u(rng), iy * a + 2e-5 * u(rng), iz * a + 2e-5 * u(rng)},
                        r * (1 + 0.002 * u(rng)), 0);
  sim->run(100);  // let contacts form and the first rebuilds happen
  return sim;
}

void BM_DemBed(benchmark::State& state) {
  const int n = int(state.range(0)), threads = int(state.range(1));
  auto sim = make_bed(n, threads);
  const long rb0 = sim->num_rebuilds();
  for (auto _ : state) sim->step();
  state.SetItemsProcessed(state.iterations() * n);  // items/s = particle-steps/s
  state.counters["bytes_per_particle"] = double(sim->memory_bytes()) / n;
  state.counters["contacts_per_particle"] = double(sim->num_contacts()) / n;
  state.counters["rebuilds"] = double(sim->num_rebuilds() - rb0);
  state.counters["dt_s"] = sim->dt();
}
}  // namespace

BENCHMARK(BM_DemBed)
    ->Args({20000, 1})
    ->Args({20000, 2})
    ->Args({60000, 1})
    ->Args({60000, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

BENCHMARK_MAIN();
