// Deck time step (contact-models.md §8): explicit dt must stay below the
// Rayleigh time T_R of the smallest particle (a Rayleigh wave must not cross
// a particle within one step); EDEM and LIGGGHTS advise 0.2-0.4 T_R.
#include <cmath>
#include <cstdio>
#include <limits>

#include "biotill/dem/timestep.hpp"
#include "deck_internal.hpp"

namespace biotill::dem::detail {

namespace {
std::string g(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}
}  // namespace

void resolve_time_step(const Reader& r, const YAML::Node& root, Deck& d) {
  const Where w = Where{}.key("time_step");
  const YAML::Node ts = root["time_step"] ? root["time_step"] : YAML::Node(YAML::NodeType::Map);
  const auto dt = r.opt_number(ts, w, "dt");
  if (dt && ts["rayleigh_fraction"]) r.fail(ts, w, "give dt or rayleigh_fraction, not both");

  double tr = std::numeric_limits<double>::infinity();
  std::string which;
  for (const auto& t : d.templates) {
    const Material& m = d.materials[d.material_index(t.material)];
    const double rmin = t.smallest_radius() * min_factor(t.size);
    const double T = rayleigh_time(rmin, m.density, m.youngs_modulus, m.poisson_ratio);
    if (T < tr) tr = T, which = "template '" + t.name + "', r = " + g(rmin) + " m";
  }
  d.rayleigh_time_s = std::isfinite(tr) ? tr : 0.0;

  if (dt) {
    const Where wd = w.key("dt");
    if (!(*dt > 0)) r.fail(ts["dt"], wd, "must be > 0 s");
    if (std::isfinite(tr)) {
      if (*dt > tr)
        r.fail(ts["dt"], wd,
               g(*dt) + " s exceeds the Rayleigh time " + g(tr) + " s of the smallest particle (" + which +
                   "): the integration is unstable; use at most " + g(0.4 * tr) + " s or rayleigh_fraction");
      if (*dt > 0.4 * tr)
        r.warn(ts["dt"], wd,
               g(*dt) + " s is " + g(*dt / tr) + " of the Rayleigh time " + g(tr) + " s (" + which +
                   "); the usual fraction is 0.2 - 0.4");
    }
    d.dt_s = *dt;
    return;
  }
  if (!std::isfinite(tr))
    r.fail(ts, w.key("dt"), "missing: without particle templates there is no Rayleigh time to take a fraction of");
  const double f = r.number(ts, w, "rayleigh_fraction");
  if (!(f > 0 && f <= 1))
    r.fail(ts["rayleigh_fraction"], w.key("rayleigh_fraction"), "must be in (0, 1] (the step would be unstable)");
  d.dt_s = f * tr;
}

}  // namespace biotill::dem::detail
