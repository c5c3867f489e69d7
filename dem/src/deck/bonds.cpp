// bonds[]: parallel-bond parameters (contact/parallel_bond.hpp; seed 001
// Table 2 gives the soil values) and the material pair they join.
#include "deck_internal.hpp"

namespace biotill::dem::detail {

void parse_bonds(const Reader& r, const YAML::Node& root, Deck& d) {
  const Where top;
  const auto list = r.list(root, top, "bonds");
  std::string defined;
  for (const auto& m : d.materials) defined += (defined.empty() ? "" : ", ") + m.name;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node& n = list[i];
    const Where w = top.key("bonds").item(i);
    r.check_map(n, w);
    const auto pair = r.list(n, w, "materials");
    if (pair.size() != 2) r.fail(n["materials"], w.key("materials"), "expected two material names");
    std::string names[2];
    for (int k = 0; k < 2; ++k) {
      if (!pair[k].IsScalar()) r.fail(pair[k], w.key("materials"), "expected a material name");
      names[k] = pair[k].Scalar();
      bool known = false;
      for (const auto& m : d.materials) known = known || m.name == names[k];
      if (!known)
        r.fail(pair[k], w.key("materials"),
               "material '" + names[k] + "' is not defined in materials (defined: " + defined + ")");
      bool particles = false;  // bonds join particles: a template must use the material
      for (const auto& t : d.templates) particles = particles || t.material == names[k];
      if (!particles)
        r.fail(pair[k], w.key("materials"), "material '" + names[k] + "' is used by no particle template");
    }
    DeckBond b;
    b.material_a = names[0];
    b.material_b = names[1];
    auto positive = [&](const char* key, const char* unit) {
      const double v = r.number(n, w, key);
      if (!(v > 0)) r.fail(n[key], w.key(key), std::string("must be > 0 ") + unit);
      return v;
    };
    b.params.normal_stiffness = positive("normal_stiffness", "N/m^3");
    b.params.shear_stiffness = positive("shear_stiffness", "N/m^3");
    b.params.critical_normal_stress = positive("critical_normal_stress", "Pa");
    b.params.critical_shear_stress = positive("critical_shear_stress", "Pa");
    b.params.radius_multiplier = positive("radius_multiplier", "(dimensionless)");
    b.formation_gap_m = r.number(n, w, "formation_gap");
    if (!(b.formation_gap_m >= 0)) r.fail(n["formation_gap"], w.key("formation_gap"), "must be >= 0 m");
    d.bonds.push_back(b);
  }
}

}  // namespace biotill::dem::detail
