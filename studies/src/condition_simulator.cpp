// One rotary-tillage condition from a base deck plus model extensions.
#include "biotill/studies/condition_simulator.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "biotill/blades/roller.hpp"
#include "biotill/common/error.hpp"
#include "biotill/common/spelling.hpp"
#include "biotill/tillage/bin_size_text.hpp"
#include "biotill/tillage/rotary.hpp"
#include "biotill/tillage/rotary_liggghts.hpp"
#include "biotill/tillage/soil_bin.hpp"

namespace biotill::studies {

namespace {

const std::vector<DeckKey> kDeckKeys = {
    {"blade", "-", "blade type of `biotill blade` or a mesh file (mm) for rows without a blade column"},
    {"blade-meshes", "-", "map: blade name in the data -> blade type or mesh file (mm)"},
    {"soil", "-", "soil preset (yrd-loam, tobacco-clay, sandy-loam-stones, xinjiang-sand)"},
    {"scale", "-", "quick or paper"},
    {"rotation", "-", "forward (down-cut) or reverse"},
    {"bin", "mm", "bin LENGTHxWIDTHxDEPTH (default: the preset's, widened to a roller's span + 100 mm)"},
    {"radius-scale", "-", "extra factor on the particle radius (tiny test beds), default 1"},
    {"seed", "-", "seed of the bed's particle insertion, default 1"},
    {"steady-revolutions", "-", "revolutions averaged after the first bite, default 1"},
    {"wall-slots", "-", "simultaneous wall contacts per particle (1..32), default 32"},
    {"roller-layout", "-", "placements of a simulated roller: seed000 (1 blade per flange, 80 mm) or seed002"},
    {"rpm", "rev/min", "shaft speed of rows without an rpm column, default 240"},
    {"speed", "m/s", "forward speed of rows without a speed_m_s column, default 0.5"},
    {"depth", "mm", "tillage depth of rows without a depth_mm column, default 100"},
    {"blades", "-", "blades on the measured shaft for rows without a blades column, default 1"},
    {"idle-torque", "N m", "extension: drivetrain no-load torque added to the shaft torque, default 0"},
    {"roller", "-", "extension: simulate the measured blades on one shaft (true/false), default false"},
    {"stone-fraction", "-", "extension: volume share of stones (2x soil radius, 2650 kg/m^3), default 0"},
    {"extra-adhesion", "J/m^3", "extension: adhesion energy density added on the blade, default 0"},
    {"pan-depth", "mm", "extension: top of a firmer layer (plough pan) below the surface, default 0 (none)"},
    {"pan-stiffness", "x seed 001", "extension: pan bonds = seed 001 Table 2 bond stiffness and strength x this, default 0 (no pan)"},
    {"rate-beta", "-", "extension: strength x (1 + beta ln(v_tip / 1 m/s)) on cohesion and adhesion, default 0"},
    {"engine", "-",
     "bundled (biotill's solver) or liggghts (LIGGGHTS 3.8 under mpirun; soils and extensions it cannot reproduce are "
     "refused), default bundled"},
    {"np", "-", "MPI processes of each LIGGGHTS run (engine: liggghts), default 1"},
};

const std::map<std::string, std::string> kResponses = {
    {"torque_Nm", "N m"},  {"per_blade_torque_Nm", "N m"}, {"power_kW", "kW"},
    {"draft_N", "N"},      {"vertical_N", "N"},            {"peak_torque_Nm", "N m"}};

template <class T>
T scalar(const YAML::Node& v, const std::string& at) {
  try {
    return v.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(at + ": value '" + v.Scalar() + "' is not valid");
  }
}

std::string fmt_bin(const tillage::BinSize& b) {
  return fmt::format("{:.6g}x{:.6g}x{:.6g}", b.length * 1e3, b.width * 1e3, b.depth * 1e3);
}

}  // namespace

const std::vector<DeckKey>& diagnosis_deck_keys() {
  static const std::vector<DeckKey> keys = [] {
    std::vector<DeckKey> k = kDeckKeys;
    for (const auto& s : tillage::settle_keys()) k.push_back({s.key, s.unit, s.doc});
    return k;
  }();
  return keys;
}
const std::map<std::string, std::string>& response_units() { return kResponses; }

DiagnosisDeck read_diagnosis_deck(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError("deck '" + path.string() + "' does not exist");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}: not valid YAML: {}", path.string(), e.mark.line + 1, e.msg));
  }
  if (!root.IsMap()) throw InputError("deck '" + path.string() + "': expected a map of key: value");
  DiagnosisDeck d;
  d.source = path;
  std::vector<std::string> valid;
  for (const auto& k : diagnosis_deck_keys()) valid.push_back(k.key);
  auto resolve = [&](const std::string& v) {
    const auto rel = path.parent_path() / v;
    return std::filesystem::path(v).is_relative() && std::filesystem::exists(rel) ? rel.string() : v;
  };
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const std::string at = fmt::format("{}:{}: key '{}'", path.string(), kv.first.Mark().line + 1, key);
    if (std::find(valid.begin(), valid.end(), key) == valid.end()) {
      const std::string best = closest_spelling(key, valid);
      throw InputError(at + " is not a diagnosis deck key" + (best.empty() ? "" : " (did you mean '" + best + "'?)"));
    }
    if (key == "blade-meshes") {
      if (!kv.second.IsMap()) throw InputError(at + ": expected a map of data blade name: type or mesh file");
      for (const auto& m : kv.second) d.blade_meshes[m.first.as<std::string>()] = resolve(m.second.as<std::string>());
      continue;
    }
    if (!kv.second.IsScalar()) throw InputError(at + ": expected a single value, not a list or map");
    const std::string text = kv.second.Scalar();
    try {
      if (key == "blade") d.blade = resolve(text);
      else if (key == "soil") d.soil = text;
      else if (key == "scale") d.scale = text;
      else if (key == "rotation") d.rotation = text;
      else if (key == "bin") d.bin = tillage::parse_bin_size_mm(text, "bin");
      else if (key == "radius-scale") d.radius_scale = scalar<double>(kv.second, at);
      else if (key == "seed") d.seed = scalar<std::uint64_t>(kv.second, at);
      else if (key.rfind("settle-", 0) == 0) tillage::set_settle_key(d.settle, key, text);
      else if (key == "steady-revolutions") d.steady_revolutions = scalar<int>(kv.second, at);
      else if (key == "wall-slots") d.wall_slots = scalar<int>(kv.second, at);
      else if (key == "roller-layout") d.roller_layout = text;
      else if (key == "rpm") d.rpm = scalar<double>(kv.second, at);
      else if (key == "speed") d.speed = scalar<double>(kv.second, at);
      else if (key == "depth") d.depth_mm = scalar<double>(kv.second, at);
      else if (key == "blades") d.blades = scalar<int>(kv.second, at);
      else if (key == "engine") {
        d.engine.name = text;
        check_engine(d.engine, "engine", "np");
      } else if (key == "np") d.engine.np = scalar<int>(kv.second, at);
      else set_extension(d.ext, key, text);
    } catch (const InputError& e) {
      const std::string msg = e.what();
      throw InputError(msg.rfind(at, 0) == 0 ? msg : at + ": " + msg);
    }
  }
  const std::string at = "deck '" + path.string() + "'";
  if (!(d.radius_scale > 0)) throw InputError(at + ": radius-scale must be > 0");
  if (d.steady_revolutions < 1) throw InputError(at + ": steady-revolutions must be >= 1");
  if (d.wall_slots < 1 || d.wall_slots > 32) throw InputError(at + ": wall-slots must be in 1..32");
  if (!(d.rpm > 0 && d.speed > 0 && d.depth_mm > 0 && d.blades >= 1))
    throw InputError(at + ": rpm, speed and depth must be > 0 and blades >= 1");
  check_engine(d.engine, at + ": engine", at + ": np");
  return d;
}

std::string deck_yaml(const DiagnosisDeck& d, const ModelExtensions& ext, const std::string& header) {
  std::ostringstream o;
  std::istringstream h(header);
  for (std::string line; std::getline(h, line);) o << "# " << line << "\n";
  o << "blade: " << d.blade << "\n";
  if (!d.blade_meshes.empty()) {
    o << "blade-meshes:\n";
    for (const auto& [k, v] : d.blade_meshes) o << "  " << k << ": " << v << "\n";
  }
  o << "soil: " << d.soil << "\nscale: " << d.scale << "\nrotation: " << d.rotation << "\n";
  if (d.bin) o << "bin: " << fmt_bin(*d.bin) << "        # mm\n";
  o << fmt::format("radius-scale: {:g}\nseed: {}\nsteady-revolutions: {}\nwall-slots: {}\nroller-layout: {}\n",
                   d.radius_scale, d.seed, d.steady_revolutions, d.wall_slots, d.roller_layout);
  for (const auto& l : tillage::settle_deck_lines(d.settle)) o << l << "\n";
  o << fmt::format("rpm: {:g}\nspeed: {:g}\ndepth: {:g}\nblades: {}\n", d.rpm, d.speed, d.depth_mm, d.blades);
  if (d.engine.liggghts()) o << fmt::format("engine: liggghts\nnp: {}\n", d.engine.np);
  for (const auto& l : ext.deck_lines()) o << l << "\n";
  return o.str();
}

ConditionSimulator::ConditionSimulator(DiagnosisDeck deck, const std::vector<Condition>& conditions,
                                       std::filesystem::path bed_cache,
                                       std::function<void(const tillage::BedProgress&)> bed_progress,
                                       bool reuse_other_builds)
    : deck_(std::move(deck)),
      pool_(std::make_shared<BedPool>(std::move(bed_cache), std::move(bed_progress), reuse_other_builds)) {
  const tillage::Scale scale = tillage::scale_from_name(deck_.scale);
  const tillage::SoilPreset preset = tillage::soil_preset(deck_.soil, scale);
  tillage::rotation_from_name(deck_.rotation);
  blades::roller_preset(deck_.roller_layout);
  validate(deck_.ext);
  if (conditions.empty()) throw InputError("diagnosis: no conditions to simulate");
  int max_blades = 1;
  for (const auto& c : conditions) {
    if (std::find(blade_names_.begin(), blade_names_.end(), c.blade) == blade_names_.end())
      blade_names_.push_back(c.blade);
    max_blades = std::max(max_blades, c.blades);
  }
  std::sort(blade_names_.begin(), blade_names_.end());
  // Meshes first: they name unknown blades; the widest roller sets the bin.
  bin_ = deck_.bin ? *deck_.bin : preset.bin;
  for (const auto& c : conditions) {
    mesh(c.blade, 1);
    if (c.blades > 1 && !roller_problems_.count(c.blade)) {
      try {
        const geometry::Box box = geometry::bounding_box(mesh(c.blade, c.blades));
        if (!deck_.bin) bin_.width = std::max(bin_.width, (box.max[1] - box.min[1]) * 1e-3 + 0.1);
      } catch (const InputError& e) {
        roller_problems_[c.blade] = e.what();  // the roller candidate is then not applicable
      }
    }
  }
  const tillage::BinSpec bs = bin_spec();
  const tillage::SoilBed planned = tillage::planned_bed(bs);
  for (const auto& c : conditions) {
    for (int n : {1, c.blades}) {
      if (n > 1 && roller_problems_.count(c.blade)) continue;
      tillage::RotarySpec rs;
      rs.blade_mm = mesh(c.blade, n);
      rs.rpm = c.rpm;
      rs.speed = c.speed;
      rs.depth = c.depth_mm * 1e-3;
      rs.rotation = tillage::rotation_from_name(deck_.rotation);
      rs.steady_revolutions = deck_.steady_revolutions;
      try {
        tillage::plan_rotary(planned, rs);
      } catch (const InputError& e) {
        if (n > 1) {  // the base model runs one blade: only the roller candidate is lost
          roller_problems_[c.blade] = fmt::format("a roller of {} at {:g} rpm, {:g} mm does not fit the bin: {}",
                                                  c.blades, c.rpm, c.depth_mm, e.what());
          continue;
        }
        throw InputError(fmt::format("condition blade={} rpm={:g} speed={:g} m/s depth={:g} mm blades={}: {}", c.blade,
                                     c.rpm, c.speed, c.depth_mm, c.blades, e.what()));
      }
    }
  }
  std::string blades_text;
  for (const auto& b : blade_names_) blades_text += " " + b + "=" + mesh_source(b);
  fingerprint_ = fmt::format(
      "diagnosis-rotary v1 bed={} rotation={} steady={} slots={} layout={} blades:{}{}", tillage::bed_key(bs),
      deck_.rotation, deck_.steady_revolutions, deck_.wall_slots, deck_.roller_layout, blades_text,
      engine_fingerprint(deck_.engine));
  // The soil's laws and the deck's own extensions on LIGGGHTS: refused before any run.
  check_engine(deck_.engine, "engine", "np");
  const std::string why = liggghts_problem(deck_.ext);
  if (!why.empty()) throw InputError("deck '" + deck_.source.string() + "': engine liggghts: " + why);
}

// The rotary spec of a condition (run and liggghts_problem).
namespace {
tillage::RotarySpec condition_spec(const DiagnosisDeck& deck, const Condition& c, const geometry::TriMesh& mesh,
                                   bool roller) {
  tillage::RotarySpec rs;
  rs.blade_mm = mesh;
  rs.blade_name = c.blade;
  rs.rpm = c.rpm;
  rs.speed = c.speed;
  rs.depth = c.depth_mm * 1e-3;
  rs.rotation = tillage::rotation_from_name(deck.rotation);
  rs.steady_revolutions = deck.steady_revolutions;
  rs.wall_slots = deck.wall_slots;
  rs.threads = 1;
  if (roller) {
    blades::RollerSpec r = blades::roller_preset(deck.roller_layout);
    rs.blade_count = c.blades;
    rs.blades_per_flange = c.blades % r.per_flange == 0 ? r.per_flange : 1;
  }
  return rs;
}
}  // namespace

std::string ConditionSimulator::liggghts_problem(const ModelExtensions& ext) const {
  if (!deck_.engine.liggghts()) return "";
  validate(ext);
  // Any condition shows the laws; the first blade, one blade, at the deck's defaults.
  tillage::BinSpec bs = bin_spec();
  tillage::SoilPreset values = tillage::soil_preset(deck_.soil, bs.scale);
  apply_bed_extensions(values, ext, bin_.depth);
  bs.values = values;
  tillage::SoilBed bed = tillage::planned_bed(bs);
  const Condition c{blade_names_.front(), deck_.rpm, deck_.speed, deck_.depth_mm, 1};
  const tillage::RotarySpec rs = condition_spec(deck_, c, mesh(c.blade, 1), false);
  try {
    const tillage::RotaryResult plan = tillage::plan_rotary(bed, rs);
    apply_run_extensions(bed, ext, plan.radius * std::abs(plan.omega));
    tillage::check_rotary_liggghts(bed, rs);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

tillage::BinSpec ConditionSimulator::bin_spec() const {
  tillage::BinSpec bs;
  bs.preset = deck_.soil;
  bs.scale = tillage::scale_from_name(deck_.scale);
  bs.size = bin_;
  bs.radius_scale = deck_.radius_scale;
  bs.seed = deck_.seed;
  bs.settle = deck_.settle;
  return bs;
}

std::string ConditionSimulator::roller_problem(const std::string& blade) const {
  const auto it = roller_problems_.find(blade);
  return it == roller_problems_.end() ? "" : it->second;
}

std::string ConditionSimulator::mesh_source(const std::string& blade) const {
  const auto it = deck_.blade_meshes.find(blade);
  if (it != deck_.blade_meshes.end()) return it->second;
  if (blade.empty()) return deck_.blade;
  return blade;
}

const geometry::TriMesh& ConditionSimulator::mesh(const std::string& blade, int blades) const {
  std::lock_guard<std::mutex> lock(mesh_mu_);
  auto& slot = meshes_[{blade, blades}];
  if (slot) return *slot;
  const std::string src = mesh_source(blade);
  const bool file = std::filesystem::exists(src);
  try {
    if (blades == 1) {
      slot = std::make_shared<geometry::TriMesh>(
          tillage::blade_mesh(src, file ? std::vector<std::string>{} : tillage::dem_blade_settings()));
    } else {
      if (file)
        throw InputError("a roller of " + std::to_string(blades) + " blades needs a blade type, not the mesh file '" +
                         src + "'");
      blades::RollerSpec r = blades::roller_preset(deck_.roller_layout);
      r.blades = blades;
      if (blades % r.per_flange != 0) r.per_flange = 1;
      slot = std::make_shared<geometry::TriMesh>(
          blades::build_roller_mesh(src, tillage::dem_blade_settings(), r));
    }
  } catch (const InputError& e) {
    meshes_.erase({blade, blades});
    throw InputError(fmt::format("blade '{}'{}: {}", blade, src == blade ? "" : " (" + src + ")", e.what()));
  }
  return *slot;
}

ParamMap ConditionSimulator::job_params(const Condition& c, const ModelExtensions& ext) const {
  const auto it = std::find(blade_names_.begin(), blade_names_.end(), c.blade);
  if (it == blade_names_.end()) throw InputError("blade '" + c.blade + "' is not one of this study's blades");
  const bool pan = ext.has_pan();
  return ParamMap{{"blade_index", double(it - blade_names_.begin())},
                  {"rpm", c.rpm},
                  {"speed_m_s", c.speed},
                  {"depth_mm", c.depth_mm},
                  {"blades", double(c.blades)},
                  {"roller", ext.roller && c.blades > 1 ? 1.0 : 0.0},
                  {"stone_fraction", ext.stone_fraction},
                  {"extra_adhesion", ext.extra_adhesion},
                  {"pan_depth_mm", pan ? ext.pan_depth_mm : 0.0},
                  {"pan_stiffness", pan ? ext.pan_stiffness : 0.0},
                  {"rate_beta", ext.rate_beta}};
}

ResponseMap ConditionSimulator::run_job(const ParamMap& p) const {
  auto get = [&](const char* k) {
    const auto it = p.find(k);
    if (it == p.end()) throw InputError(std::string("diagnosis job: parameter '") + k + "' missing");
    return it->second;
  };
  const auto bi = static_cast<std::size_t>(std::lround(get("blade_index")));
  if (bi >= blade_names_.size()) throw InputError("diagnosis job: blade index out of range");
  Condition c{blade_names_[bi], get("rpm"), get("speed_m_s"), get("depth_mm"),
              static_cast<int>(std::lround(get("blades")))};
  ModelExtensions e;
  e.roller = get("roller") != 0;
  e.stone_fraction = get("stone_fraction");
  e.extra_adhesion = get("extra_adhesion");
  e.pan_depth_mm = get("pan_depth_mm");
  e.pan_stiffness = get("pan_stiffness");
  e.rate_beta = get("rate_beta");
  const auto where = [&] {
    std::string x;
    for (const auto& l : e.deck_lines()) x += ", " + l.substr(0, l.find("  "));
    return fmt::format("run blade={} rpm={:g} speed={:g} m/s depth={:g} mm blades={}{}: ", c.blade, c.rpm, c.speed,
                       c.depth_mm, c.blades, x);
  };
  try {
    return run(c, e);
  } catch (const InputError& ex) {
    throw InputError(where() + ex.what());
  } catch (const NumericalError& ex) {
    throw NumericalError(where() + ex.what());
  }
}

ResponseMap ConditionSimulator::run(const Condition& c, const ModelExtensions& ext) const {
  validate(ext);
  tillage::BinSpec bs = bin_spec();
  tillage::SoilPreset values = tillage::soil_preset(deck_.soil, bs.scale);
  apply_bed_extensions(values, ext, bin_.depth);
  if (ext.changes_bed()) bs.values = values;
  tillage::SoilBed bed = pool_->get(bs);
  const bool roller = ext.roller && c.blades > 1;
  const tillage::RotarySpec rs = condition_spec(deck_, c, mesh(c.blade, roller ? c.blades : 1), roller);
  const tillage::RotaryResult plan = tillage::plan_rotary(bed, rs);
  apply_run_extensions(bed, ext, plan.radius * std::abs(plan.omega));
  // LIGGGHTS: the case folder of the job's key (the idle torque is not in
  // it: it does not change the run).
  const tillage::RotaryResult r = run_rotary_job(deck_.engine, bed, rs, job_key(fingerprint_, job_params(c, ext)));
  // One simulated blade stands for each blade on the shaft (the papers' practice).
  const double k = roller ? 1.0 : c.blades;
  const double idle = ext.idle_torque_Nm;
  const double torque = k * r.mean_drive_torque + idle;
  return ResponseMap{{"torque_Nm", torque},
                     {"per_blade_torque_Nm", torque / c.blades},
                     {"power_kW", (k * r.mean_power + idle * std::abs(r.omega)) * 1e-3},
                     {"draft_N", -k * r.mean_fx},
                     {"vertical_N", k * r.mean_fz},
                     {"peak_torque_Nm", k * r.peak_drive_torque + idle}};
}

}  // namespace biotill::studies
