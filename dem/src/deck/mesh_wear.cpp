// meshes[].track_loads / wear_constant / groups: per-triangle loads and
// Archard wear (seed 002 eq 9, mesh_loads.hpp) of a deck mesh.
#include <cctype>
#include <set>

#include "deck_internal.hpp"

namespace biotill::dem::detail {

void parse_mesh_wear(const Reader& r, const YAML::Node& n, const Where& w, DeckMesh& m) {
  const auto alpha = r.opt_number(n, w, "wear_constant");
  if (alpha && !(*alpha >= 0)) r.fail(n["wear_constant"], w.key("wear_constant"), "must be >= 0 1/Pa (m^2/N)");
  m.wear_constant = alpha.value_or(0);
  m.track_loads = r.boolean(n, w, "track_loads");
  if (n["track_loads"] && !m.track_loads && alpha)
    r.fail(n["track_loads"], w.key("track_loads"), "is false but wear_constant is given (wear needs the loads)");
  m.track_loads = m.track_loads || bool(alpha);

  const auto groups = r.list(n, w, "groups");
  if (!groups.empty() && !m.track_loads)
    r.fail(n["groups"], w.key("groups"), "need track_loads: true or a wear_constant (groups report loads and wear)");
  std::set<std::string> names;
  const long nt = long(m.triangles.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const Where wg = w.key("groups").item(g);
    r.check_map(groups[g], wg);
    DeckMeshGroup grp;
    grp.name = r.string(groups[g], wg, "name");
    bool ok = !grp.name.empty();
    for (char c : grp.name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
    if (!ok) r.fail(groups[g]["name"], wg.key("name"), "'" + grp.name + "' must be letters, digits, '_' or '-'");
    if (!names.insert(grp.name).second)
      r.fail(groups[g]["name"], wg.key("name"), "group '" + grp.name + "' is defined twice in this mesh");
    const auto tris = r.list(groups[g], wg, "triangles");
    const Where wt = wg.key("triangles");
    if (tris.empty()) r.fail(groups[g]["triangles"], wt, "needs at least one triangle index");
    std::set<long> seen;
    for (const auto& t : tris) {
      long i = -1;
      if (!t.IsScalar()) r.fail(t, wt, "expected a triangle index (integer)");
      try {
        i = t.as<long>();
      } catch (const YAML::Exception&) {
        r.fail(t, wt, "expected a triangle index (integer), got '" + t.Scalar() + "'");
      }
      if (i < 0 || i >= nt)
        r.fail(t, wt, "triangle " + std::to_string(i) + " out of range: the mesh file has " + std::to_string(nt) +
                          " triangles (0-based indices 0 to " + std::to_string(nt - 1) + ")");
      if (!seen.insert(i).second) r.fail(t, wt, "triangle " + std::to_string(i) + " listed twice");
      grp.triangles.push_back(int(i));
    }
    m.groups.push_back(std::move(grp));
  }
}

}  // namespace biotill::dem::detail
