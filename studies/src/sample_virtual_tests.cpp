// The soil-calibration sample tests (repose, direct shear, sliding plate) as
// virtual tests: any of their results can be a calibration target.
#include <fmt/format.h>

#include "biotill/common/error.hpp"
#include "biotill/common/spelling.hpp"
#include "biotill/studies/soil_parameters.hpp"
#include "biotill/studies/virtual_test.hpp"
#include "biotill/tillage/repose_test.hpp"
#include "biotill/tillage/shear_box.hpp"
#include "biotill/tillage/slide_plate.hpp"

namespace biotill::studies {

namespace {

/// The preset with a job's parameters and the replicate's seed.
tillage::SoilPreset job_preset(const tillage::SoilPreset& base, const ParamMap& params, int& replicate) {
  tillage::SoilPreset p = base;
  replicate = 0;
  for (const auto& [k, v] : params) {
    if (k == kReplicateKey) replicate = static_cast<int>(std::lround(v));
    else apply_soil_parameter(p, k, v);
  }
  return p;
}

template <class Spec, class Run>
VirtualTest sample_test(const std::string& name, const std::string& what, const tillage::SoilPreset& preset,
                        const std::string& scale, Spec spec, std::uint64_t seed, std::vector<ResponseInfo> responses,
                        Run run) {
  VirtualTest t;
  t.name = name;
  t.fingerprint = fmt::format("{} v1 soil={} scale={} seed={} (default set-up of tillage/{})", name, preset.name,
                              scale, seed, what);
  t.description = fmt::format("{} of {} ({})", what, preset.name, scale);
  for (const auto& s : soil_parameters(preset)) t.parameters.push_back(s.info);
  t.responses = std::move(responses);
  t.run = [preset, spec, seed, run](const ParamMap& params) {
    int r = 0;
    const tillage::SoilPreset p = job_preset(preset, params, r);
    Spec s = spec;
    s.seed = seed + static_cast<std::uint64_t>(r);
    s.threads = 1;
    return run(p, s);
  };
  return t;
}

}  // namespace

VirtualTest calibration_sample_test(const std::string& name, const std::string& soil, const std::string& scale,
                                    std::uint64_t seed) {
  const tillage::SoilPreset preset = tillage::soil_preset(soil, tillage::scale_from_name(scale));
  if (name == "repose") {
    tillage::ReposeSpec spec;
    tillage::plan_repose(preset, spec);
    return sample_test(name, "lifted-cylinder angle of repose", preset, scale, spec, seed,
                       {{"angle_deg", "deg", "angle of repose of the heap"}},
                       [](const tillage::SoilPreset& p, const tillage::ReposeSpec& s) {
                         return ResponseMap{{"angle_deg", tillage::run_repose(p, s).angle_deg}};
                       });
  }
  if (name == "shear") {
    tillage::ShearBoxSpec spec;
    tillage::plan_shear_box(preset, spec);
    return sample_test(name, "direct shear box, Mohr-Coulomb fit", preset, scale, spec, seed,
                       {{"cohesion_kPa", "kPa", "Mohr-Coulomb cohesion c"},
                        {"friction_angle_deg", "deg", "Mohr-Coulomb friction angle phi"},
                        {"r_squared", "-", "of the Mohr-Coulomb line"}},
                       [](const tillage::SoilPreset& p, const tillage::ShearBoxSpec& s) {
                         const tillage::ShearBoxResult r = tillage::run_shear_box(p, s);
                         return ResponseMap{{"cohesion_kPa", r.fit.cohesion * 1e-3},
                                            {"friction_angle_deg", r.fit.friction_deg},
                                            {"r_squared", r.fit.r_squared}};
                       });
  }
  if (name == "slide") {
    tillage::SlidePlateSpec spec;
    tillage::plan_slide_plate(preset, spec);
    return sample_test(name, "soil block on a sliding steel plate", preset, scale, spec, seed,
                       {{"mu_effective", "-", "mean tangential / mean normal force"},
                        {"friction_force_N", "N", "mean tangential force"},
                        {"normal_force_N", "N", "mean normal force"}},
                       [](const tillage::SoilPreset& p, const tillage::SlidePlateSpec& s) {
                         const tillage::SlidePlateResult r = tillage::run_slide_plate(p, s);
                         return ResponseMap{{"mu_effective", r.mu_effective},
                                            {"friction_force_N", r.mean_friction_force},
                                            {"normal_force_N", r.mean_normal_force}};
                       });
  }
  const std::string near = closest_spelling(name, {"repose", "shear", "slide"});
  throw InputError("'" + name + "' is not a sample test (repose, shear, slide)" +
                   (near.empty() ? "" : "; did you mean '" + near + "'?"));
}

}  // namespace biotill::studies
