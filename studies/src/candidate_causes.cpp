// Candidate causes of a discrepancy: mechanisms, parameters, signatures.
#include "biotill/studies/candidate_causes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace biotill::studies {

namespace {
const std::vector<std::string> kKeys = {"idle-torque", "roller", "stones", "adhesion", "plough-pan", "strain-rate"};
bool has_response(const MeasuredData& d, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (std::find(d.responses.begin(), d.responses.end(), n) != d.responses.end()) return true;
  return false;
}
bool always(const Condition&, const std::vector<double>&) { return true; }

/// A cause with one continuous parameter: an extension field, 0 = off.
CandidateCause one_parameter(const char* key, const char* title, const char* signature, const char* param,
                             const char* unit, double level, double ModelExtensions::*field,
                             const ModelExtensions& deck_ext) {
  CandidateCause c;
  c.key = key;
  c.title = title;
  c.signature = signature;
  c.params = {{param, unit, false, 0, {level}}};
  c.apply = [field](ModelExtensions& e, const std::vector<double>& t) { e.*field = t[0]; };
  c.affects = always;
  if (deck_ext.*field > 0) c.not_applicable = std::string("the deck already has ") + param;
  return c;
}
}  // namespace

const std::vector<std::string>& candidate_keys() { return kKeys; }

ResponseMap with_idle_torque(ResponseMap r, double T0, double rpm, int blades) {
  if (T0 == 0) return r;
  auto add = [&](const char* k, double v) {
    auto it = r.find(k);
    if (it != r.end()) it->second += v;
  };
  add("torque_Nm", T0);
  add("peak_torque_Nm", T0);
  add("per_blade_torque_Nm", T0 / blades);
  add("power_kW", T0 * rpm * 2 * M_PI / 60 * 1e-3);
  return r;
}

std::vector<CandidateCause> candidate_library(const MeasuredData& data, const DiagnosisDeck& deck,
                                              const CandidateLevels& lv, double soil_radius_mm) {
  std::vector<CandidateCause> out;
  const bool torque = has_response(data, {"torque_Nm", "per_blade_torque_Nm", "power_kW", "peak_torque_Nm"});
  std::set<double> depths, rpms;
  std::set<int> counts;
  for (const auto& r : data.rows) depths.insert(r.condition.depth_mm), rpms.insert(r.condition.rpm),
                                  counts.insert(r.condition.blades);
  {
    CandidateCause c;
    c.key = "idle-torque";
    c.title = "drivetrain / idle torque";
    c.signature = "a constant torque offset: the same absolute shortfall at every condition, so a relative shortfall "
                  "that shrinks as the torque grows (with depth and blade count)";
    c.analytic = true;
    c.params = {{"idle-torque", "N m", false, 0, {}}};
    c.apply = [](ModelExtensions& e, const std::vector<double>& t) { e.idle_torque_Nm = t[0]; };
    c.affects = always;
    if (!torque) c.not_applicable = "the data have no torque or power response";
    else if (deck.ext.idle_torque_Nm != 0) c.not_applicable = "the deck already has an idle torque";
    out.push_back(c);
  }
  {
    CandidateCause c;
    c.key = "roller";
    c.title = "multi-blade interaction (simulate the measured roller)";
    c.signature = "residuals that depend on the blade count: one simulated blade times the count misses the "
                  "interaction of neighbouring blades through the soil";
    c.apply = [](ModelExtensions& e, const std::vector<double>&) { e.roller = true; };
    c.affects = [](const Condition& cd, const std::vector<double>&) { return cd.blades > 1; };
    if (*counts.rbegin() <= 1) c.not_applicable = "every measured condition has one blade";
    else if (deck.ext.roller) c.not_applicable = "the deck already simulates the roller";
    out.push_back(c);
  }
  out.push_back(one_parameter(
      "stones", "stones or gravel in the soil",
      "measured above simulated with a heavy upper tail and a spread that grows with depth (stones hit now and "
      "then; seed 002 blames gravel)",
      "stone-fraction", "-", lv.stone_fraction, &ModelExtensions::stone_fraction, deck.ext));
  out.push_back(one_parameter("adhesion", "soil-steel adhesion",
                              "an extra resistance proportional to the blade's wetted area: a shortfall growing with "
                              "depth, nearly independent of speed",
                              "extra-adhesion", "J/m^3", lv.extra_adhesion, &ModelExtensions::extra_adhesion, deck.ext));
  {
    CandidateCause c;
    c.key = "plough-pan";
    c.title = "a firmer layer below a depth (plough pan)";
    c.signature = "no shortfall at shallow depths and a growing one once the blade reaches below a depth: a kink "
                  "in the trend against depth";
    // The pan's top can only be placed between measured depths: midpoints.
    std::vector<double> mids;
    for (auto it = depths.begin(); std::next(it) != depths.end(); ++it) mids.push_back(0.5 * (*it + *std::next(it)));
    while (mids.size() > 3) {  // keep three, evenly spread
      std::vector<double> keep = {mids.front(), mids[mids.size() / 2], mids.back()};
      mids = keep;
    }
    c.params = {{"pan-depth", "mm", true, 0, mids}, {"pan-stiffness", "x seed 001", false, 0, {lv.pan_stiffness}}};
    c.apply = [](ModelExtensions& e, const std::vector<double>& t) {
      e.pan_depth_mm = t[0];
      e.pan_stiffness = t[1];
    };
    // The blade's lowest point stays a particle diameter above the pan: no effect.
    const double clear = 2 * soil_radius_mm;
    c.affects = [clear](const Condition& cd, const std::vector<double>& t) {
      return t[1] > 0 && cd.depth_mm + clear > t[0];
    };
    if (mids.empty()) c.not_applicable = "the data have one depth only";
    else if (deck.ext.has_pan()) c.not_applicable = "the deck already has a plough pan";
    else if (deck.soil == "tobacco-clay") c.not_applicable = "the tobacco-clay preset has bonded layers of its own";
    out.push_back(c);
  }
  CandidateCause rate = one_parameter("strain-rate", "strain-rate dependence of soil strength",
                                      "a shortfall that grows with the blade's speed (rpm), through cohesion and "
                                      "adhesion x (1 + beta ln(v_tip / 1 m/s))",
                                      "rate-beta", "-", lv.rate_beta, &ModelExtensions::rate_beta, deck.ext);
  if (rpms.size() < 2 && rate.not_applicable.empty()) rate.not_applicable = "the data have one shaft speed only";
  out.push_back(rate);
  return out;
}

}  // namespace biotill::studies
