// Built-in virtual tests: the chisel draft test of tillage/chisel.hpp on a
// preset whose DEM values are the job's parameters, and an analytic test with
// a known answer for the unit tests.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <future>
#include <mutex>

#include "biotill/common/error.hpp"
#include "biotill/common/spelling.hpp"
#include "biotill/studies/bed_pool.hpp"
#include "biotill/studies/soil_parameters.hpp"
#include "biotill/studies/virtual_test.hpp"
#include "biotill/tillage/chisel.hpp"
#include "biotill/tillage/rotary.hpp"
#include "biotill/tillage/rotary_liggghts.hpp"
#include "biotill/tillage/soil_bin.hpp"

namespace biotill::studies {

const ParameterInfo* VirtualTest::parameter(const std::string& n) const {
  for (const auto& p : parameters)
    if (p.name == n) return &p;
  return nullptr;
}
const ResponseInfo* VirtualTest::response(const std::string& n) const {
  for (const auto& r : responses)
    if (r.name == n) return &r;
  return nullptr;
}
std::vector<std::string> VirtualTest::parameter_names() const {
  std::vector<std::string> v;
  for (const auto& p : parameters) v.push_back(p.name);
  return v;
}
std::vector<std::string> VirtualTest::response_names() const {
  std::vector<std::string> v;
  for (const auto& r : responses) v.push_back(r.name);
  return v;
}

namespace {

// ---- analytic -------------------------------------------------------------
// The seven seed-000 parameters on their Table 3 ranges (X1..X7).
struct Ref {
  const char* name;
  const char* unit;
  double low, high;
};
constexpr Ref kRefs[7] = {{"soil_soil_friction", "-", 0.4, 0.7},
                          {"soil_soil_rolling_friction", "-", 0.15, 0.3},
                          {"soil_steel_friction", "-", 0.3, 0.6},
                          {"soil_steel_rolling_friction", "-", 0.15, 0.35},
                          {"yield_strength", "Pa", 30000, 70000},
                          {"cohesion_energy_density", "J/m^3", 7000, 15000},
                          {"adhesion_energy_density", "J/m^3", 500, 1200}};

std::array<double, 7> coded_refs(const ParamMap& params) {
  std::array<double, 7> u{};
  for (int i = 0; i < 7; ++i) {
    const auto it = params.find(kRefs[i].name);
    const double c = 0.5 * (kRefs[i].low + kRefs[i].high), h = 0.5 * (kRefs[i].high - kRefs[i].low);
    u[i] = it == params.end() ? 0.0 : (it->second - c) / h;
  }
  return u;
}

std::uint64_t splitmix(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Standard normal deviate from the job's values (Box–Muller on SplitMix64).
double job_normal(const ParamMap& params, std::uint64_t seed, int which) {
  std::string text = fmt::format("{} {}", seed, which);
  for (const auto& [k, v] : params) text += fmt::format(" {}={:.17g}", k, v);
  std::uint64_t s = tillage::detail::fnv1a(text);
  const double u1 = (double(splitmix(s) >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = double(splitmix(s) >> 11) * 0x1.0p-53;
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

double vertical_truth(const ParamMap& params) {
  const auto u = coded_refs(params);
  return -60 - 20 * u[2] + 15 * u[4] - 8 * u[6];
}

// ---- chisel ---------------------------------------------------------------
int replicate_of(const ParamMap& params) {
  const auto it = params.find(kReplicateKey);
  return it == params.end() ? 0 : static_cast<int>(std::lround(it->second));
}

/// The bed of a job: the soil-material and soil-soil parameters (changes_bed)
/// go into its preparation, the soil-steel ones into `run_only`.
using BedSpecFn =
    std::function<tillage::BinSpec(const ParamMap&, std::vector<std::pair<std::string, double>>*)>;
BedSpecFn job_bed_spec(const tillage::SoilPreset& preset, const std::vector<SoilParameter>& sp,
                       const tillage::BinSpec& base, std::uint64_t seed) {
  return [preset, sp, base, seed](const ParamMap& params, std::vector<std::pair<std::string, double>>* run_only) {
    tillage::SoilPreset bed_values = preset;
    for (const auto& [k, v] : params) {
      if (k == kReplicateKey) continue;
      const auto it = std::find_if(sp.begin(), sp.end(), [&](const SoilParameter& s) { return s.info.name == k; });
      if (it == sp.end()) {
        apply_soil_parameter(bed_values, k, v);  // throws the unknown-name message
        throw InputError("parameter '" + k + "' does not apply to the " + bed_values.name + " preset");
      }
      if (it->changes_bed) apply_soil_parameter(bed_values, k, v);
      else if (run_only) run_only->emplace_back(k, v);
    }
    tillage::BinSpec bs = base;
    bs.values = bed_values;
    bs.seed = seed + static_cast<std::uint64_t>(replicate_of(params));
    return bs;
  };
}

}  // namespace

double analytic_draft_truth(const ParamMap& params) {
  const auto u = coded_refs(params);
  // Main effects as seed 000 Table 5 found them (X2, X4 none), mild
  // interactions and curvature so that the surface is not a plane.
  return 560 + 58 * u[0] + 100 * u[2] - 81 * u[4] + 67 * u[5] + 23 * u[6] + 4 * u[0] * u[2] - 3 * u[0] * u[4] -
         6 * u[2] * u[2] + 4 * u[4] * u[4] + 1.5 * u[2] * u[2] * u[2];
}

VirtualTest analytic_test(double noise_N, std::uint64_t seed) {
  if (!(noise_N >= 0)) throw InputError(fmt::format("analytic test: noise = {:g} N must be >= 0", noise_N));
  VirtualTest t;
  t.name = "analytic";
  t.fingerprint = fmt::format("analytic v1 noise={:.17g} seed={}", noise_N, seed);
  t.description = fmt::format("known smooth function of the seed-000 parameters, noise sd {:g} N", noise_N);
  for (const auto& r : kRefs) {
    ParameterInfo p;
    p.name = r.name;
    p.unit = r.unit;
    p.description = "analytic test input (Table 3 range " + fmt::format("{:g}-{:g}", r.low, r.high) + ")";
    p.min = 0;
    p.baseline = 0.5 * (r.low + r.high);
    t.parameters.push_back(p);
  }
  t.responses = {{"draft_N", "N", "draft (truth + noise)"}, {"vertical_N", "N", "vertical force (truth + noise)"}};
  t.run = [noise_N, seed](const ParamMap& params) {
    return ResponseMap{{"draft_N", analytic_draft_truth(params) + noise_N * job_normal(params, seed, 0)},
                       {"vertical_N", vertical_truth(params) + noise_N * job_normal(params, seed, 1)}};
  };
  return t;
}

VirtualTest chisel_test(const ChiselTestOptions& opt) {
  const tillage::SoilPreset preset = tillage::soil_preset(opt.soil, tillage::scale_from_name(opt.scale));
  const std::vector<SoilParameter> sp = soil_parameters(preset);
  tillage::BinSpec base;
  base.preset = opt.soil;
  base.scale = preset.scale;
  base.size = opt.bin ? *opt.bin : tillage::chisel_bin(preset);
  base.seed = opt.seed;
  base.threads = 1;
  base.settle = opt.settle;
  tillage::ChiselSpec cs;
  cs.depth = opt.depth;
  cs.speed = opt.speed;
  cs.entry = opt.entry;
  cs.steady = opt.steady;
  cs.threads = 1;
  tillage::plan_chisel(tillage::planned_bed(base), cs);  // input errors before any job runs

  VirtualTest t;
  t.name = "chisel";
  const auto& g = cs.geometry;
  t.fingerprint = fmt::format(
      "chisel v1 soil={} scale={} bed={} depth={:.17g} speed={:.17g} entry={:.17g} steady={:.17g} "
      "margin={:.17g} sample={} dt={:.17g} curv={:.17g} geometry={:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
      "{:.17g},{:.17g}",
      opt.soil, opt.scale, tillage::bed_key(base), cs.depth, cs.speed, cs.entry, cs.steady, cs.start_margin,
      cs.sample_every, cs.dt, cs.mesh_curvature_cos, g.width, g.chord, g.bend_radius, g.rake_deg, g.point_length,
      g.nose_thickness, g.height, g.arc_step_deg);
  t.description = fmt::format("chisel draft, {} ({}), bin {:.0f} x {:.0f} x {:.0f} mm, depth {:.0f} mm, {:g} m/s",
                              opt.soil, opt.scale, base.size->length * 1e3, base.size->width * 1e3,
                              base.size->depth * 1e3, cs.depth * 1e3, cs.speed);
  for (const auto& s : sp) t.parameters.push_back(s.info);
  t.responses = {{"draft_N", "N", "mean draft over the steady window"},
                 {"draft_sd_N", "N", "sd of the draft samples over the window"},
                 {"vertical_N", "N", "mean vertical force (> 0 pushes the shank up)"},
                 {"lateral_N", "N", "mean lateral force"},
                 {"draft_trend_N_m", "N/m", "least-squares slope of the draft over the window"},
                 {"bulk_density_kg_m3", "kg/m^3", "bulk density of the prepared bed"},
                 {"particles", "-", "particles in the bed"}};
  auto pool = std::make_shared<BedPool>(opt.bed_cache, opt.bed_progress, opt.reuse_other_builds);
  const std::uint64_t seed = opt.seed;
  const BedSpecFn bed_spec = job_bed_spec(preset, sp, base, seed);
  // Jobs on one bed share its preparation (about 40 % of a quick-scale job).
  t.setup.key = [bed_spec](const ParamMap& params) { return tillage::bed_key(bed_spec(params, nullptr)); };
  t.setup.ready = [pool](const std::string& key) { return pool->ready(key); };
  t.run = [bed_spec, cs, pool](const ParamMap& params) {
    std::vector<std::pair<std::string, double>> run_only;
    tillage::SoilBed bed = pool->get(bed_spec(params, &run_only));
    for (const auto& [k, v] : run_only) apply_soil_parameter(bed.preset, k, v);
    const tillage::ChiselResult r = tillage::run_chisel(bed, cs);
    return ResponseMap{{"draft_N", r.mean_draft},
                       {"draft_sd_N", r.sd_draft},
                       {"vertical_N", r.mean_vertical},
                       {"lateral_N", r.mean_lateral},
                       {"draft_trend_N_m", r.draft_trend},
                       {"bulk_density_kg_m3", bed.bulk_density},
                       {"particles", static_cast<double>(r.particles)}};
  };
  return t;
}

VirtualTest rotary_test(const RotaryTestOptions& opt) {
  const tillage::SoilPreset preset = tillage::soil_preset(opt.soil, tillage::scale_from_name(opt.scale));
  const std::vector<SoilParameter> sp = soil_parameters(preset);
  tillage::BinSpec base;
  base.preset = opt.soil;
  base.scale = preset.scale;
  base.size = opt.bin ? *opt.bin : preset.bin;
  base.seed = opt.seed;
  base.threads = 1;
  base.settle = opt.settle;
  tillage::RotarySpec rs;
  const bool file = std::filesystem::exists(opt.blade);
  rs.blade_mm = tillage::blade_mesh(opt.blade, file ? std::vector<std::string>{} : tillage::dem_blade_settings());
  rs.blade_name = opt.blade;
  rs.rpm = opt.rpm;
  rs.speed = opt.speed;
  rs.depth = opt.depth;
  rs.wall_slots = opt.wall_slots;
  rs.threads = 1;
  tillage::plan_rotary(tillage::planned_bed(base), rs);  // input errors before any job runs
  check_engine(opt.engine, "rotary test: engine", "rotary test: np");
  // Laws LIGGGHTS cannot reproduce: refused by name before any job runs.
  if (opt.engine.liggghts()) tillage::check_rotary_liggghts(tillage::planned_bed(base), rs);

  VirtualTest t;
  t.name = "rotary";
  std::uint64_t mesh_hash = 0;
  {
    std::string m;
    for (const auto& v : rs.blade_mm.vertices) m += fmt::format("{:.9g},{:.9g},{:.9g};", v[0], v[1], v[2]);
    mesh_hash = tillage::detail::fnv1a(m);
  }
  t.fingerprint = fmt::format("rotary v1 soil={} scale={} bed={} blade={} mesh={:x} rpm={:.17g} speed={:.17g} "
                              "depth={:.17g} slots={} steady={}{}",
                              opt.soil, opt.scale, tillage::bed_key(base), opt.blade, mesh_hash, rs.rpm, rs.speed,
                              rs.depth, rs.wall_slots, rs.steady_revolutions, engine_fingerprint(opt.engine));
  t.description = fmt::format("rotary tillage, {} blade, {} ({}), bin {:.0f} x {:.0f} x {:.0f} mm, {:g} rpm, {:g} m/s, "
                              "{:.0f} mm{}",
                              opt.blade, opt.soil, opt.scale, base.size->length * 1e3, base.size->width * 1e3,
                              base.size->depth * 1e3, rs.rpm, rs.speed, rs.depth * 1e3,
                              opt.engine.liggghts() ? fmt::format(", LIGGGHTS 3.8 np {}", opt.engine.np) : "");
  for (const auto& s : sp) t.parameters.push_back(s.info);
  t.responses = {{"torque_Nm", "N m", "mean drive torque over the steady window"},
                 {"peak_torque_Nm", "N m", "largest drive torque sample in the window"},
                 {"power_kW", "kW", "mean shaft power"},
                 {"draft_N", "N", "mean soil force against travel"},
                 {"vertical_N", "N", "mean vertical soil force on the blade"},
                 {"particles", "-", "particles in the bed"}};
  auto pool = std::make_shared<BedPool>(opt.bed_cache, opt.bed_progress, opt.reuse_other_builds);
  const BedSpecFn bed_spec = job_bed_spec(preset, sp, base, opt.seed);
  t.setup.key = [bed_spec](const ParamMap& params) { return tillage::bed_key(bed_spec(params, nullptr)); };
  t.setup.ready = [pool](const std::string& key) { return pool->ready(key); };
  t.run = [bed_spec, rs, pool, engine = opt.engine, fingerprint = t.fingerprint](const ParamMap& params) {
    std::vector<std::pair<std::string, double>> run_only;
    tillage::SoilBed bed = pool->get(bed_spec(params, &run_only));
    for (const auto& [k, v] : run_only) apply_soil_parameter(bed.preset, k, v);
    const tillage::RotaryResult r = run_rotary_job(engine, bed, rs, job_key(fingerprint, params));
    return ResponseMap{{"torque_Nm", r.mean_drive_torque},
                       {"peak_torque_Nm", r.peak_drive_torque},
                       {"power_kW", r.mean_power * 1e-3},
                       {"draft_N", -r.mean_fx},
                       {"vertical_N", r.mean_fz},
                       {"particles", static_cast<double>(r.particles)}};
  };
  return t;
}

std::vector<std::string> virtual_test_names() { return {"chisel", "rotary", "repose", "shear", "slide", "analytic"}; }

VirtualTest make_virtual_test(const std::string& name, const ChiselTestOptions& chisel) {
  if (name == "analytic") return analytic_test();
  if (name == "chisel") return chisel_test(chisel);
  if (name == "rotary") return rotary_test({});
  if (name == "repose" || name == "shear" || name == "slide") return calibration_sample_test(name);
  const std::string near = closest_spelling(name, virtual_test_names());
  throw InputError(fmt::format("--test '{}' is not a virtual test (valid: chisel, rotary, repose, shear, slide, analytic){}", name,
                               near.empty() ? "" : "; did you mean '" + near + "'?"));
}

}  // namespace biotill::studies
