// Mesh walls of a deck: read through geometry/ (assimp for STL, exact OBJ),
// converted from the file's unit (CAD: mm) to m, and checked: a wall mesh
// must be a closed, oriented 2-manifold (docs/geometry.md checks) unless the
// deck allows an open surface, which must still be manifold.
#include <filesystem>

#include "biotill/common/error.hpp"
#include "biotill/geometry/checks.hpp"
#include "biotill/geometry/mesh_io.hpp"
#include "deck_internal.hpp"

namespace biotill::dem::detail {

namespace fs = std::filesystem;

namespace {
double unit_to_m(const std::string& u) {
  if (u == "mm") return 1e-3;
  if (u == "cm") return 1e-2;
  if (u == "in") return 0.0254;
  return 1.0;  // "m" (the registry admits only these four)
}
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : "; ") + x;
  return s;
}
}  // namespace

void parse_meshes(const Reader& r, const YAML::Node& root, Deck& d) {
  const Where top;
  const auto list = r.list(root, top, "meshes");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node& n = list[i];
    const Where w = top.key("meshes").item(i);
    r.check_map(n, w);
    DeckMesh m;
    const std::string file = r.string(n, w, "file");
    fs::path p(file);
    if (p.is_relative()) p = fs::path(d.path).parent_path() / p;
    m.file = p.string();
    m.material = r.string(n, w, "material");
    bool known = false;
    for (const auto& x : d.materials) known = known || x.name == m.material;
    if (!known) r.fail(n["material"], w.key("material"), "material '" + m.material + "' is not defined in materials");
    const Where wf = w.key("file");
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      r.fail(n["file"], wf, "mesh file '" + file + "' not found (looked for " + m.file + ")");
    geometry::TriMesh tm;
    try {
      tm = geometry::read_mesh(p);
    } catch (const Error& e) {
      r.fail(n["file"], wf, "mesh file '" + file + "' could not be read: " + e.what());
    }
    m.unit_to_m = unit_to_m(r.string(n, w, "unit"));
    m.allow_open = r.boolean(n, w, "allow_open");
    const geometry::MeshCheck c = geometry::check_mesh(tm);
    if (!m.allow_open && !c.valid())
      r.fail(n["file"], wf,
             "mesh file '" + file + "' is not a closed, outward 2-manifold: " + join(c.problems) +
                 " (set allow_open: true for a deliberately open surface such as a plate)");
    if (m.allow_open && (c.nonmanifold_edges > 0 || c.nonmanifold_vertices > 0 || c.degenerate_triangles > 0))
      r.fail(n["file"], wf,
             "mesh file '" + file + "' is not manifold (" + std::to_string(c.nonmanifold_edges) +
                 " non-manifold edges, " + std::to_string(c.nonmanifold_vertices) + " non-manifold vertices, " +
                 std::to_string(c.degenerate_triangles) + " degenerate triangles)");
    m.offset = r.vec3(n, w, "offset");
    for (const auto& v : tm.vertices)
      m.vertices.push_back(Vec3{v[0] * m.unit_to_m, v[1] * m.unit_to_m, v[2] * m.unit_to_m} + m.offset);
    m.triangles = tm.triangles;

    if (n["rotation"]) {
      const YAML::Node rn = n["rotation"];
      const Where wr = w.key("rotation");
      r.check_map(rn, wr);
      m.rotates = true;
      m.rotation_point = r.vec3(rn, wr, "point");
      m.rotation_axis = r.vec3(rn, wr, "axis");
      if (!(norm(m.rotation_axis) > 0)) r.fail(rn["axis"], wr.key("axis"), "must be non-zero");
      m.rotation_axis = (1.0 / norm(m.rotation_axis)) * m.rotation_axis;
      const auto rpm = r.opt_number(rn, wr, "rpm");
      const auto rad = r.opt_number(rn, wr, "rad_per_s");
      if (bool(rpm) == bool(rad)) r.fail(rn, wr, "give exactly one of rpm or rad_per_s");
      m.omega_rad_s = rpm ? *rpm * 2.0 * M_PI / 60.0 : *rad;
      m.ramp_s = r.number(rn, wr, "ramp_time");
      if (m.ramp_s < 0) r.fail(rn["ramp_time"], wr.key("ramp_time"), "must be >= 0 s");
    }
    if (n["translation"]) {
      const YAML::Node tn = n["translation"];
      const Where wt = w.key("translation");
      r.check_map(tn, wt);
      m.velocity = r.vec3(tn, wt, "velocity");
    }
    parse_mesh_wear(r, n, w, m);
    d.meshes.push_back(std::move(m));
  }
}

}  // namespace biotill::dem::detail
