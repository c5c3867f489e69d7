// Soil-bin preparation (docs/tillage.md "Bin preparation"): fill loosely
// layer by layer, settle under gravity (seed 000: contacts stop rising; seed
// 003: speed < 0.05 m/s and KE < 0.01 J), trim to the working depth (seed 000
// cuts 800 mm to 250 mm), settle again and trim once more, so that no particle
// top lies above the surface in the stored bed.
#include "biotill/tillage/soil_bin.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "biotill/common/build_id.hpp"
#include "biotill/common/error.hpp"
#include "biotill/dem/insertion.hpp"
#include "biotill/dem/rng.hpp"
#include "biotill/dem/timestep.hpp"

namespace biotill::tillage {

namespace {
constexpr double kPi = 3.14159265358979323846;

void check(bool ok, const std::string& key, double v, const std::string& what) {
  if (!ok) throw InputError("soil bin: " + key + " = " + std::to_string(v) + " " + what);
}

SoilPreset scaled_preset(const BinSpec& s) {
  SoilPreset p = s.values ? *s.values : soil_preset(s.preset, s.scale);
  check(s.radius_scale > 0 && std::isfinite(s.radius_scale), "radius_scale", s.radius_scale, "must be > 0");
  p.nominal_radius *= s.radius_scale;
  for (auto& inc : p.inclusions) inc.nominal_radius *= s.radius_scale;
  return p;
}

BinSize bin_size(const BinSpec& s, const SoilPreset& p) {
  BinSize b = s.size ? *s.size : p.bin;
  const double dmax = 2 * p.nominal_radius * dem::max_factor(p.size);
  check(b.length >= 4 * dmax, "bin length", b.length, "m must hold at least 4 particle diameters");
  check(b.width >= 4 * dmax, "bin width", b.width, "m must hold at least 4 particle diameters");
  check(b.depth >= 3 * dmax, "bin depth", b.depth, "m must hold at least 3 particle diameters");
  return b;
}

void validate_spec(const BinSpec& s) {
  check(s.overfill >= 0 && s.overfill <= 2, "overfill", s.overfill, "must be in [0, 2]");
  check(s.count >= 0, "count", double(s.count), "must be >= 0 (0: fill to the bulk density)");
  check(s.insert_solid_fraction > 0 && s.insert_solid_fraction <= 0.35, "insert_solid_fraction",
        s.insert_solid_fraction, "must be in (0, 0.35] (random insertion jams near 0.38)");
  check(s.default_solid_fraction > 0 && s.default_solid_fraction < 0.74, "default_solid_fraction",
        s.default_solid_fraction, "must be in (0, 0.74)");
  check(s.dt_fraction > 0 && s.dt_fraction <= 1, "dt_fraction", s.dt_fraction, "must be in (0, 1]");
  const auto& c = s.settle;
  auto finite = [](double v) { return std::isfinite(v); };
  check(finite(c.check_interval) && c.check_interval > 0, "settle-check-interval", c.check_interval, "s must be > 0");
  check(finite(c.min_time) && c.min_time >= 0, "settle-min-time", c.min_time, "s must be >= 0");
  check(finite(c.max_time) && c.max_time > c.min_time, "settle-max-time", c.max_time,
        "s must exceed settle-min-time = " + std::to_string(c.min_time) + " s");
  check(finite(c.time) && c.time > 0, "settle-time", c.time, "s must be > 0");
  check(finite(c.speed_percentile) && c.speed_percentile > 0 && c.speed_percentile <= 100, "settle-speed-percentile",
        c.speed_percentile, "% must be in (0, 100]");
  check(finite(c.max_speed) && c.max_speed > 0, "settle-max-speed", c.max_speed, "m/s must be > 0");
  check(finite(c.max_rms_speed) && c.max_rms_speed > 0, "settle-max-rms-speed", c.max_rms_speed, "m/s must be > 0");
  check(finite(c.contact_rise) && c.contact_rise >= 0, "settle-contact-rise", c.contact_rise, "must be >= 0");
}

using Clock = std::chrono::steady_clock;

// The q-th percentile (0 < q <= 100) of the particle speeds, by selection.
double speed_percentile(const dem::Particles& p, double q, std::vector<double>& buf) {
  const std::size_t n = p.size();
  if (n == 0) return 0;
  buf.resize(n);
  for (std::size_t i = 0; i < n; ++i) buf[i] = dot(p.v[i], p.v[i]);
  const std::size_t rank = std::max<std::size_t>(1, std::size_t(std::ceil(q / 100.0 * double(n))));
  const std::size_t k = std::min(n - 1, rank - 1);
  std::nth_element(buf.begin(), buf.begin() + std::ptrdiff_t(k), buf.end());
  return std::sqrt(buf[k]);
}

// Runs until the criteria hold (or, Mode::time, for c.time); returns the
// simulated time.
double settle(dem::Simulation& sim, const SettleCriteria& c, const std::string& stage,
              const std::function<void(const BedProgress&)>& progress) {
  const bool fixed = c.mode == SettleCriteria::Mode::time;
  const double end = fixed ? c.time : c.max_time;
  const long k = std::max(1L, long(std::lround(c.check_interval / sim.dt())));
  const long total = std::max(1L, long(std::lround(end / sim.dt())));
  const double t0 = sim.time();
  const long s0 = sim.steps_done();
  const auto w0 = Clock::now();
  std::size_t last_contacts = 0;
  bool have_last = false;
  std::vector<double> buf;
  double mass = 0;
  for (double m : sim.particles().mass) mass += m;
  while (true) {
    sim.run(std::min(k, total - (sim.steps_done() - s0)));
    const long done = sim.steps_done() - s0;
    const double t = sim.time() - t0;
    const auto& p = sim.particles();
    const double vq = speed_percentile(p, c.speed_percentile, buf);
    const double vrms = mass > 0 ? std::sqrt(2 * sim.kinetic_energy() / mass) : 0.0;
    const std::size_t contacts = sim.num_contacts();
    if (progress) {
      BedProgress bp;
      bp.stage = stage;
      bp.particles = p.size();
      bp.time = t;
      bp.end_time = end;
      bp.speed_percentile = vq;
      bp.rms_speed = vrms;
      bp.contacts = contacts;
      const double wall = std::chrono::duration<double>(Clock::now() - w0).count();
      bp.particle_steps_per_s = wall > 0 ? double(done) * double(p.size()) / wall : 0;
      bp.eta_s = done > 0 ? wall / double(done) * double(total - done) : -1;
      bp.criteria = c;
      progress(bp);
    }
    bool ok = false;
    if (fixed) {
      ok = done >= total;
    } else if (t >= c.min_time) {
      if (c.mode == SettleCriteria::Mode::kinetic) {
        ok = vq < c.max_speed && vrms < c.max_rms_speed;
      } else {
        // A bed resting under gravity has more contacts than particles; the
        // free-fall start (no contacts, no rise) must not count as settled.
        ok = have_last && contacts >= p.size() && double(contacts) <= double(last_contacts) * (1 + c.contact_rise);
      }
    }
    if (ok) return t;
    if (done >= total)
      throw NumericalError(fmt::format(
          "soil bin {}: not settled after {:.4g} s ({} speed {:.3g} m/s against settle-max-speed {:.3g} m/s, RMS "
          "speed {:.3g} m/s against settle-max-rms-speed {:.3g} m/s, {} contacts); raise settle-max-time, relax "
          "those, or use settle-mode time",
          stage, t, fmt::format("{:g}th-percentile", c.speed_percentile), vq, c.max_speed, vrms, c.max_rms_speed,
          contacts));
    last_contacts = contacts;
    have_last = true;
  }
}

// Particles whose top lies at or below the surface, in id order.
std::vector<BedParticle> trimmed(const dem::Simulation& sim, double surface) {
  const auto& p = sim.particles();
  std::vector<BedParticle> out;
  for (std::size_t id = 0; id < p.size(); ++id) {
    const int i = sim.index_of(std::int64_t(id));
    if (p.x[i].z + p.radius[i] <= surface) out.push_back({p.x[i], p.radius[i], p.type[i]});
  }
  return out;
}

std::unique_ptr<dem::Simulation> make_sim(const SoilPreset& preset, const BinSize& b, double dt,
                                          const std::vector<BedParticle>& ps, int threads, int wall_slots = 16) {
  dem::SimulationConfig cfg;
  cfg.dt = dt;
  cfg.threads = threads;
  // A particle on a blade's finely sampled cutting edge touches up to ~12 edge
  // vertices (docs/tillage.md "DEM blade settings").
  cfg.wall_slots = wall_slots;
  auto sim = std::make_unique<dem::Simulation>(contact_table(preset), cfg);
  const int wall = preset.tool_material;
  // Floor and four sides; the top stays open (the blade enters from x < 0
  // above the surface, planes act on particles only).
  sim->add_plane({{0, 0, 0}, {0, 0, 1}, wall, {}});
  sim->add_plane({{0, 0, 0}, {1, 0, 0}, wall, {}});
  sim->add_plane({{b.length, 0, 0}, {-1, 0, 0}, wall, {}});
  sim->add_plane({{0, 0, 0}, {0, 1, 0}, wall, {}});
  sim->add_plane({{0, b.width, 0}, {0, -1, 0}, wall, {}});
  for (const auto& q : ps) sim->add_sphere(q.x, q.radius, q.material);
  return sim;
}

double particle_mass(const SoilPreset& p, const BedParticle& q) {
  return p.materials.at(q.material).density * 4.0 / 3.0 * kPi * q.radius * q.radius * q.radius;
}

// Loose random fill: each layer's mass (bulk density x its thickness, the top
// layer + overfill) in its own slab at insert_solid_fraction, slabs stacked
// from the floor up in layer order (bottom layer first).
std::vector<BedParticle> fill(const BinSpec& s, const SoilPreset& p, const BinSize& b) {
  std::vector<BedParticle> out;
  double cursor = 0;
  const int nl = int(p.layers.size());
  const double vmean = 4.0 / 3.0 * kPi * std::pow(p.nominal_radius, 3) * dem::mean_cube_factor(p.size);
  // Target mass per layer; with s.count the masses are rescaled to that many
  // mean-size particles.
  std::vector<double> mass(nl, 0.0);
  double total_n = 0;
  for (int k = 0; k < nl; ++k) {
    const SoilLayer& L = p.layers[k];
    const double rho = p.materials.at(L.material).density;
    const double z_hi = b.depth - L.top;
    const double z_lo = k == nl - 1 ? 0.0 : std::max(0.0, b.depth - L.bottom);
    if (z_hi <= z_lo) continue;
    const double bulk = p.bulk_density > 0 ? p.bulk_density : s.default_solid_fraction * rho;
    mass[k] = bulk * b.length * b.width * ((z_hi - z_lo) + (k == 0 ? s.overfill * b.depth : 0.0));
    total_n += mass[k] / (rho * vmean);
  }
  // With s.count: whole particles per layer (rounded; the top layer takes the
  // remainder), masses rescaled to match for the slab heights.
  std::vector<long> count(nl, 0);
  if (s.count > 0) {
    long rest = s.count;
    for (int k = nl - 1; k >= 1; --k) {
      count[k] = std::lround(double(s.count) * mass[k] / (p.materials.at(p.layers[k].material).density * vmean) / total_n);
      rest -= count[k];
    }
    count[0] = std::max(0L, rest);
    for (int k = 0; k < nl; ++k) mass[k] = count[k] * p.materials.at(p.layers[k].material).density * vmean;
  }
  for (int k = nl - 1; k >= 0; --k) {
    if (mass[k] <= 0) continue;
    const SoilLayer& L = p.layers[k];
    const dem::Material& m = p.materials.at(L.material);
    double layer_mass = mass[k];
    const double h = layer_mass / (m.density * s.insert_solid_fraction * b.length * b.width);
    const dem::Region region = dem::Region::box({0, 0, cursor}, {b.length, b.width, cursor + h});
    cursor += h;
    std::vector<dem::InsertedSphere> layer;
    for (std::size_t j = 0; j < p.inclusions.size(); ++j) {
      const Inclusion& inc = p.inclusions[j];
      if (inc.layer != L.name) continue;
      dem::InsertionSpec is;
      is.region = region;
      is.size = inc.size;
      is.nominal_radius = inc.nominal_radius;
      is.count = std::max(1L, long(std::lround(inc.count_fraction * layer_mass / (m.density * vmean))));
      is.seed = dem::mix_seed(s.seed, 1000 + 10 * k + j);
      is.what = "soil bin " + inc.name + " in layer " + L.name;
      const auto stones = dem::insert_spheres(is, layer);
      const double rho_i = p.materials.at(inc.material).density;
      if (s.count > 0) count[k] = std::max(0L, count[k] - long(stones.size()));
      for (const auto& q : stones) {
        out.push_back({q.x, q.radius, inc.material});
        layer_mass -= rho_i * 4.0 / 3.0 * kPi * q.radius * q.radius * q.radius;
      }
      layer.insert(layer.end(), stones.begin(), stones.end());
    }
    dem::InsertionSpec is;
    is.region = region;
    is.size = p.size;
    is.nominal_radius = p.nominal_radius;
    if (s.count > 0) {
      if (count[k] == 0) continue;
      is.count = count[k];
    } else {
      is.target_mass = std::max(layer_mass, 1e-12);
      is.density = m.density;
    }
    is.seed = dem::mix_seed(s.seed, k);
    is.what = "soil bin layer " + L.name;
    const auto soil = dem::insert_spheres(is, layer);
    for (const auto& q : soil) out.push_back({q.x, q.radius, L.material});
  }
  return out;
}
}  // namespace

SettleCriteria::Mode settle_mode_from_name(const std::string& name) {
  if (name == "kinetic") return SettleCriteria::Mode::kinetic;
  if (name == "contacts") return SettleCriteria::Mode::contacts;
  if (name == "time") return SettleCriteria::Mode::time;
  throw InputError("settle-mode = '" + name + "': must be kinetic, contacts or time");
}

const char* settle_mode_name(SettleCriteria::Mode m) {
  switch (m) {
    case SettleCriteria::Mode::kinetic: return "kinetic";
    case SettleCriteria::Mode::contacts: return "contacts";
    case SettleCriteria::Mode::time: return "time";
  }
  return "?";
}

namespace {
struct SettleField {
  const char* key;
  double SettleCriteria::*field;
  const char* unit;
  double lo, hi;  // allowed range (lo exclusive unless lo_closed)
  bool lo_closed;
  const char* doc;
};
// One row per numeric setting: name, member, unit, range, doc.
const SettleField kSettleFields[] = {
    {"settle-time", &SettleCriteria::time, "s", 0, 1e4, false, "settling time of settle-mode time"},
    {"settle-max-time", &SettleCriteria::max_time, "s", 0, 1e4, false,
     "kinetic/contacts: give up (error) after this simulated time"},
    {"settle-min-time", &SettleCriteria::min_time, "s", 0, 1e4, true, "kinetic/contacts: no test before this time"},
    {"settle-check-interval", &SettleCriteria::check_interval, "s", 0, 10, false,
     "simulated time between tests (and progress lines)"},
    {"settle-speed-percentile", &SettleCriteria::speed_percentile, "%", 0, 100, false,
     "kinetic: percentile of the particle speeds tested against settle-max-speed"},
    {"settle-max-speed", &SettleCriteria::max_speed, "m/s", 0, 100, false,
     "kinetic: that percentile of the speeds must be below this (seed 003: 0.05)"},
    {"settle-max-rms-speed", &SettleCriteria::max_rms_speed, "m/s", 0, 100, false,
     "kinetic: RMS speed sqrt(2 KE / total mass) must be below this"},
    {"settle-contact-rise", &SettleCriteria::contact_rise, "-", 0, 1, true,
     "contacts: largest relative rise of the contact count over one interval"},
};
}  // namespace

const std::vector<SettleKey>& settle_keys() {
  static const std::vector<SettleKey> keys = [] {
    std::vector<SettleKey> k{{"settle-mode", "-",
                              "when a bed is settled: kinetic (a speed percentile and the RMS speed below limits), "
                              "contacts (the contact count stops rising) or time (a fixed settling time)"}};
    const SettleCriteria d;
    for (const auto& f : kSettleFields)
      k.push_back({f.key, f.unit, fmt::format("{}, default {:g}", f.doc, d.*(f.field))});
    return k;
  }();
  return keys;
}

void set_settle_key(SettleCriteria& c, const std::string& key, const std::string& value) {
  if (key == "settle-mode") {
    try {
      c.mode = settle_mode_from_name(value);
    } catch (const InputError&) {
      throw InputError("settle-mode = '" + value + "': must be kinetic, contacts or time");
    }
    return;
  }
  for (const auto& f : kSettleFields) {
    if (key != f.key) continue;
    double v = 0;
    std::size_t used = 0;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    const bool in = std::isfinite(v) && (f.lo_closed ? v >= f.lo : v > f.lo) && v <= f.hi;
    if (used == 0 || used != value.size() || !in)
      throw InputError(fmt::format("{} = '{}' {}: must be a number in {}{:g}, {:g}]", key, value, f.unit,
                                   f.lo_closed ? "[" : "(", f.lo, f.hi));
    c.*(f.field) = v;
    return;
  }
  throw InputError("'" + key + "' is not a settle setting");
}

std::vector<std::string> settle_deck_lines(const SettleCriteria& c) {
  const SettleCriteria d;
  std::vector<std::string> out;
  if (c.mode != d.mode) out.push_back(std::string("settle-mode: ") + settle_mode_name(c.mode));
  for (const auto& f : kSettleFields)
    if (c.*(f.field) != d.*(f.field)) out.push_back(fmt::format("{}: {:.17g}", f.key, c.*(f.field)));
  return out;
}

std::string bed_progress_line(const BedProgress& p) {
  const SettleCriteria& c = p.criteria;
  std::string crit;
  if (c.mode == SettleCriteria::Mode::kinetic)
    crit = fmt::format(", p{:g} speed {:.3g} m/s (< {:.3g}), RMS {:.3g} m/s (< {:.3g})", c.speed_percentile,
                       p.speed_percentile, c.max_speed, p.rms_speed, c.max_rms_speed);
  else if (c.mode == SettleCriteria::Mode::contacts)
    crit = fmt::format(", {} contacts", p.contacts);
  std::string eta = "?";
  if (p.eta_s >= 0) eta = p.eta_s < 120 ? fmt::format("{:.0f} s", p.eta_s) : fmt::format("{:.1f} min", p.eta_s / 60);
  return fmt::format("  {}: {:.3g} / {:.3g} s simulated, {} particles{}, {:.3g} particle-steps/s, {} {}", p.stage, p.time,
                     p.end_time, p.particles, crit, p.particle_steps_per_s,
                     c.mode == SettleCriteria::Mode::time ? "ETA" : "at most", eta);
}

double bed_time_step(const SoilPreset& p, double dt_fraction) {
  double rmin = p.nominal_radius * dem::min_factor(p.size);
  for (const auto& inc : p.inclusions) rmin = std::min(rmin, inc.nominal_radius * dem::min_factor(inc.size));
  double dt = std::numeric_limits<double>::infinity();
  for (int k = 0; k < int(p.materials.size()); ++k) {
    if (k == p.tool_material) continue;
    const auto& m = p.materials[k];
    dt = std::min(dt, dem::rayleigh_time_step(rmin, m.density, m.youngs_modulus, m.poisson_ratio, dt_fraction));
  }
  // Hysteretic spring (seed 004 eqs 3-4): K_2 = 5 R* Y / e^2; for a pair of
  // equal spheres and for a sphere on a wall K_2/m* = 5 r Y / (e^2 m), largest
  // at the smallest radius. 20 steps per K_2 period.
  auto hyst = [&](const dem::ContactModelSpec& s, int a, int b) {
    if (s.normal != dem::NormalModel::hysteretic_spring) return;
    const auto& ma = p.materials[a];
    const double Y = std::min(ma.yield_strength, p.materials[b].yield_strength);
    const double mass = ma.density * 4.0 / 3.0 * kPi * rmin * rmin * rmin;
    const double w = std::sqrt(5 * rmin * Y / (s.restitution * s.restitution * mass));
    if (w > 0) dt = std::min(dt, 2 * kPi / w / 20);
  };
  for (int a = 0; a < int(p.materials.size()); ++a)
    for (int b = 0; b < int(p.materials.size()); ++b) {
      if (a == p.tool_material) continue;
      const dem::ContactModelSpec* s = &p.default_law;
      for (const auto& l : p.laws)
        if ((l.a == a && l.b == b) || (l.a == b && l.b == a)) s = &l.spec;
      hyst(*s, a, b);
    }
  return dt;
}

SoilBed planned_bed(const BinSpec& spec) {
  validate_spec(spec);
  SoilBed bed;
  bed.preset = scaled_preset(spec);
  bed.size = bin_size(spec, bed.preset);
  bed.dt = bed_time_step(bed.preset, spec.dt_fraction);
  bed.key = bed_key(spec);
  return bed;
}

SoilBed prepare_bed(const BinSpec& spec, const std::filesystem::path& cache_dir) {
  SoilBed bed = planned_bed(spec);
  const std::filesystem::path file = cache_dir.empty() ? std::filesystem::path{} : cache_dir / ("bed-" + bed.key + ".bin");
  if (!file.empty() && std::filesystem::exists(file)) {
    std::string data = detail::read_cache_file(file);
    SoilBed cached = bed;
    // Another build's bed is prepared again unless asked: its code may differ.
    if (detail::decode_bed(data, cached) && (cached.build == build_id() || spec.reuse_other_builds)) {
      cached.from_cache = true;
      return cached;
    }
  }
  auto sim = make_sim(bed.preset, bed.size, bed.dt, fill(spec, bed.preset, bed.size), spec.threads);
  bed.settle_time = settle(*sim, spec.settle, "settling", spec.progress);
  auto first = trimmed(*sim, bed.size.depth);
  sim = make_sim(bed.preset, bed.size, bed.dt, first, spec.threads);
  SettleCriteria again = spec.settle;
  again.min_time = std::min(again.min_time, 2 * again.check_interval);
  // The trimmed bed only relaxes: a fixed settle takes a fifth of the time.
  again.time = 0.2 * again.time;
  bed.settle_time += settle(*sim, again, "settling after trimming", spec.progress);
  bed.contacts = sim->num_contacts();
  bed.kinetic_energy = sim->kinetic_energy();
  bed.particles = trimmed(*sim, bed.size.depth);
  double mass = 0;
  for (const auto& q : bed.particles) mass += particle_mass(bed.preset, q);
  bed.bulk_density = mass / (bed.size.length * bed.size.width * bed.size.depth);
  bed.build = build_id();
  if (!file.empty()) detail::write_cache_file(file, detail::encode_bed(bed));
  return bed;
}

std::unique_ptr<dem::Simulation> bed_simulation(const SoilBed& bed, double dt, int threads, int wall_slots) {
  if (wall_slots < 1 || wall_slots > dem::Simulation::kMaxWallSlots)
    throw InputError("wall_slots = " + std::to_string(wall_slots) + " must be in 1.." + std::to_string(dem::Simulation::kMaxWallSlots));
  auto sim = make_sim(bed.preset, bed.size, dt > 0 ? dt : bed.dt, bed.particles, threads, wall_slots);
  if (bed.preset.bond) {
    const int type = sim->add_bond_type(*bed.preset.bond);
    // EDEM forms bonds between particles within the contact radius at the
    // bond formation time; here: surfaces closer than 10 % of a nominal radius.
    for (const auto& L : bed.preset.layers)
      if (L.bonded) sim->bond_touching(type, 0.1 * bed.preset.nominal_radius, L.material, L.material);
  }
  return sim;
}

}  // namespace biotill::tillage
