// DEM acceptance benchmark (DEM-solver issue): a settled bed of 60 000
// r = 4 mm spheres (Hertz-Mindlin + SJKR + EPSD2, seed 000 Table 2 soil)
// cut 100 mm deep by a bent-plate blade mesh (396 triangles, 200 mm radius)
// rotating at 240 rpm about a horizontal axis and advancing at 0.5 m/s.
// items_per_second = particle-steps per second. Results: docs/BENCHMARKS.md.
//
// The bed is built once per process (jittered simple-cubic lattice, then
// kSettleSteps under gravity) and copied into each benchmark, so the settle
// cost is outside the timed loop (BIOTILL_BENCH_BED=file caches the settled
// state between runs). Each benchmark then lets the blade enter
// for kEntrySteps (untimed) and times a fixed number of steps, so 1 and 2
// threads time exactly the same motion.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <vector>

#include "biotill/dem/neighbor_list.hpp"
#include "biotill/dem/simulation.hpp"
#include "biotill/dem/timestep.hpp"
#include "seed000_soil.hpp"

using namespace biotill::dem;

namespace {
constexpr double kR = 4e-3;                  // sphere radius, m
constexpr int kNz = 20;  // layers: 0.16 m deep bed
constexpr double kOmega = 240.0 * 2 * M_PI / 60;  // rad/s
constexpr double kBladeR = 0.2, kDepth = 0.1, kAdvance = 0.5;  // m, m, m/s

long env_long(const char* name, long dflt) {
  const char* s = std::getenv(name);
  return s ? std::atol(s) : dflt;
}
// Lattice size (env BIOTILL_BENCH_NX, _NY: scaling runs); default 75 x 40 x 20
// = 60 000 spheres, 0.6 x 0.32 x 0.16 m.
const int kNx = int(env_long("BIOTILL_BENCH_NX", 75)), kNy = int(env_long("BIOTILL_BENCH_NY", 40));

ContactTable soil_table() {
  const Material soil = bench_dem::seed000_soil();
  Material steel{"steel", 7865, 2 * 7.9e10 * (1 + 0.3), 0.3};
  const ContactModelSpec s = bench_dem::seed000_soil_law();
  ContactTable t({soil, steel}, s);
  ContactModelSpec sw = s;  // soil-steel, seed 000 Table 2 (initial values, like bench_dem)
  sw.restitution = 0.36;
  sw.friction = 0.5;
  sw.rolling_friction = 0.17;
  sw.cohesion_energy_density = 1500;
  t.set(0, 1, sw);
  return t;
}

// Rotary-tiller L blade: a 50 x 6 mm plate swept along a radial shank
// (60 -> 170 mm), a 90 degree bend of 30 mm radius towards +y and a lateral
// part at 200 mm radius. Axis y through 'pivot'; phi0 = start angle of the
// radial direction from straight down, towards +x.
MeshWall blade_mesh(Vec3 pivot, double phi0) {
  const Vec3 er{std::sin(phi0), 0, -std::cos(phi0)}, ey{0, 1, 0};
  const Vec3 et{-std::cos(phi0), 0, -std::sin(phi0)};  // direction of motion for omega > 0
  const double w = 0.05, th = 0.006, rb = 0.03, r0 = 0.06, r1 = kBladeR - rb;
  struct Station {
    double rho, y, ang;  // centreline (radius, y) and bend angle (0 radial, pi/2 lateral)
  };
  std::vector<Station> st;
  for (int k = 0; k <= 10; ++k) st.push_back({r0 + (r1 - r0) * k / 10, 0, 0});
  for (int k = 1; k <= 8; ++k) {
    const double a = 0.5 * M_PI * k / 8;
    st.push_back({r1 + rb * std::sin(a), rb - rb * std::cos(a), a});
  }
  for (int k = 1; k <= 6; ++k) st.push_back({kBladeR, rb + 0.06 * k / 6, 0.5 * M_PI});
  const double u[4] = {-w / 2, -w / 6, w / 6, w / 2};
  std::vector<Vec3> V;
  for (const auto& s : st) {
    const Vec3 c = pivot + s.rho * er + s.y * ey;
    const Vec3 n = (-std::sin(s.ang)) * er + std::cos(s.ang) * ey;  // thickness direction
    for (int k = 0; k < 4; ++k) V.push_back(c + u[k] * et + (-th / 2) * n);
    for (int k = 0; k < 4; ++k) V.push_back(c + u[3 - k] * et + (th / 2) * n);
  }
  std::vector<std::array<int, 3>> T;
  const int ns = int(st.size());
  for (int s = 0; s + 1 < ns; ++s)
    for (int k = 0; k < 8; ++k) {
      const int a = 8 * s + k, b = 8 * s + (k + 1) % 8, c = a + 8, d = b + 8;
      T.push_back({a, c, d});
      T.push_back({a, d, b});
    }
  for (int s : {0, ns - 1})
    for (int k = 0; k < 3; ++k) {  // end caps: bottom point k faces top point 7 - k
      const int b0 = 8 * s + k, b1 = b0 + 1, t0 = 8 * s + 7 - k, t1 = t0 - 1;
      T.push_back({b0, b1, t1});
      T.push_back({b0, t1, t0});
    }
  return MeshWall(std::move(V), std::move(T), 1);
}

// Built once: the lattice bed after settling under gravity.
const Simulation& settled_bed() {
  static std::unique_ptr<Simulation> sim = [] {
    SimulationConfig c;
    const auto table = soil_table();
    const Material& soil = table.material(0);
    c.dt = rayleigh_time_step(kR, soil.density, soil.youngs_modulus, soil.poisson_ratio, 0.2);
    c.threads = 2;
    if (const long skin_um = env_long("BIOTILL_BENCH_SKIN_UM", 0); skin_um > 0) c.skin = 1e-6 * skin_um;
    c.reorder_every = int(env_long("BIOTILL_BENCH_REORDER_EVERY", c.reorder_every));
    // Extra-pair candidate margin in thousandths of a skin (0: search every step).
    c.extra_pair_margin = 1e-3 * double(env_long("BIOTILL_BENCH_EXTRA_MARGIN_MILLI", long(1000 * c.extra_pair_margin)));
    auto s = std::make_unique<Simulation>(table, c);
    const double a = 2 * kR * 0.998;
    s->add_box({-a / 2, -a / 2, -a / 2}, {kNx * a - a / 2, kNy * a - a / 2, 0.6}, 0);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> un(-1, 1);
    for (int iz = 0; iz < kNz; ++iz)
      for (int iy = 0; iy < kNy; ++iy)
        for (int ix = 0; ix < kNx; ++ix)
          s->add_sphere({ix * a + 2e-5 * un(rng), iy * a + 2e-5 * un(rng), iz * a + 2e-5 * un(rng)},
                        kR * (1 + 0.002 * un(rng)), 0);
    // Optional cache of the settled bed (BIOTILL_BENCH_BED=file): the same
    // state bitwise, without the settling cost on every run.
    const char* cache = std::getenv("BIOTILL_BENCH_BED");
    if (cache) {
      std::ifstream in(cache, std::ios::binary);
      if (in) {
        s->load_state(in, cache);
        return s;
      }
    }
    s->run(env_long("BIOTILL_BENCH_SETTLE_STEPS", 1500));
    if (cache) {
      std::ofstream out(cache, std::ios::binary);
      s->save_state(out);
    }
    return s;
  }();
  return *sim;
}

void BM_DemBladeBed(benchmark::State& state) {
  const int threads = int(state.range(0));
  Simulation sim = settled_bed();
  sim.set_threads(threads);
  const auto& P = sim.particles();
  const int n = int(P.size());
  double ztop = 0, vmean = 0;
  for (int i = 0; i < n; ++i) {
    ztop = std::max(ztop, P.x[i].z + P.radius[i]);
    vmean += norm(P.v[i]) / n;
  }
  const double a = 2 * kR * 0.998;  // lattice spacing (bed length kNx a)
  const Vec3 pivot{std::min(0.2, 0.5 * kNx * a), std::min(0.1, 0.5 * kNy * a), ztop + kBladeR - kDepth};
  MeshWall blade = blade_mesh(pivot, 66.0 * M_PI / 180);  // tip 19 mm above the surface
  blade.set_rotation(pivot, {0, 1, 0}, [](double) { return kOmega; });
  blade.set_translation([](double) { return Vec3{kAdvance, 0, 0}; });
  const std::size_t ntri = blade.num_triangles();
  sim.add_mesh(std::move(blade));
  sim.run(env_long("BIOTILL_BENCH_ENTRY_STEPS", 150));
  const long rb0 = sim.num_rebuilds(), ws0 = sim.num_wall_searches(), st0 = sim.steps_done();
  const long xs0 = sim.num_extra_searches(), wp0 = sim.num_wall_particle_searches();
  for (auto _ : state) sim.step();
  const long steps = sim.steps_done() - st0;
  state.SetItemsProcessed(state.iterations() * n);  // items/s = particle-steps/s
  state.counters["bytes_per_particle"] = double(sim.memory_bytes()) / n;
  state.counters["contacts_per_particle"] = double(sim.num_contacts()) / n;
  state.counters["rebuilds_per_step"] = double(sim.num_rebuilds() - rb0) / double(steps);
  state.counters["extra_pairs_at_end"] = double(sim.num_extra_pairs());
  state.counters["extra_searches_per_step"] = double(sim.num_extra_searches() - xs0) / double(steps);
  state.counters["wall_searches_per_step"] = double(sim.num_wall_searches() - ws0) / double(steps);
  state.counters["wall_particle_searches_per_step"] = double(sim.num_wall_particle_searches() - wp0) / double(steps);
  state.counters["mesh_triangles"] = double(ntri);
  state.counters["blade_Fx_N"] = sim.mesh(0).force().x;
  state.counters["blade_Fz_N"] = sim.mesh(0).force().z;
  state.counters["settled_mean_speed_mm_s"] = 1e3 * vmean;
  state.counters["skin_mm"] = 1e3 * sim.skin();
  state.counters["dt_us"] = 1e6 * sim.dt();
}
// The neighbour-list build alone (cell sort, pair search, transpose) on the
// settled bed, at the engine's skin: the rebuild share of a blade step.
void BM_DemNeighborBuild(benchmark::State& state) {
  const int threads = int(state.range(0));
  const Simulation& sim = settled_bed();
  NeighborList nl;
  for (auto _ : state) nl.build(sim.particles(), sim.skin(), threads);
  state.SetItemsProcessed(state.iterations() * long(sim.particles().size()));
  state.counters["entries_per_particle"] = double(nl.num_pairs()) / double(sim.particles().size());
}
}  // namespace

BENCHMARK(BM_DemNeighborBuild)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DemBladeBed)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(env_long("BIOTILL_BENCH_STEPS", 100))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
