#include "biotill/blades/blade.hpp"

#include <fmt/format.h>

#include <cmath>

#include "biotill/common/atomic_write.hpp"
#include "biotill/common/error.hpp"
#include "layout.hpp"

namespace biotill::blades {

namespace detail {
Blade build_l_blade(const Params& p, const std::string& what);
Blade build_bionic(const Params& p, const ClawInput* claw, const std::string& what);

Blade build_it_blade(const std::string& type, const Params& p, const std::string& what) {
  const ITGeom g = it_geom(p, what);
  const LayoutFn layout = [&](double d) { return it_layout(g, d, nullptr); };
  return build_plate_blade(type, p, layout, g.rho1 + 0.01, g.R, g.R, p.str("hand") == "left", what);
}
}  // namespace detail

namespace {

double it_radius(const std::string& type) {
  if (type == "it225") return 225;
  if (type == "it245") return 245;
  if (type == "it260") return 260;
  return 0;
}

// Defaults are literature estimates (docs/blades.md): the exact GB/T 5669
// drawings were not available.
std::vector<ParamDef> common_tail() {
  return {
      {"hole_diameter", "12.5", "mm", "bolt hole diameter (M12 clearance); 0 = no holes", {}},
      {"hole_pitch", "35", "mm", "distance between the two bolt holes; 0 = one hole", {}},
      {"hole_offset", "17", "mm", "first hole centre from the handle's inner end", {}},
      {"bend_step", "3", "deg", "largest angle one facet of the curved section spans (remeshing of the bend)", {}},
      {"hand", "right", "", "right: sidelong part bent towards +y; left: the mirror image (y -> -y)", {"right", "left"}},
  };
}

std::vector<ParamDef> it_defs(double R) {
  std::vector<ParamDef> d = {
      {"radius", fmt::format("{}", R), "mm", "rotation radius: largest distance from the shaft (y) axis", {}},
      {"width", "60", "mm", "width of the lengthwise part at the bending line and of the sidelong part", {}},
      {"handle_width", "40", "mm", "width of the handle", {}},
      {"handle_length", "70", "mm", "handle length from its inner end to the start of the side cutting edge", {}},
      {"thickness", "8", "mm", "plate thickness", {}},
      {"bend_angle", "120", "deg", "bending angle between lengthwise and sidelong part (seed 002/004: 110-130; 180 = flat)", {}},
      {"bend_radius", "25", "mm", "inner bending radius (seed 002: 20-30); at least thickness/2", {}},
      {"end_face_height", "52", "mm", "tangent edge end face height: sidelong part length beyond the curved section (seed 002: 48-56)", {}},
      {"edge_start_radius", "auto", "mm", "start radius ρ0 of the Archimedes-spiral side cutting edge (auto: radius - 130)", {}},
      {"edge_end_radius", "auto", "mm", "end radius of the side cutting edge (auto: radius - 80)", {}},
      {"edge_span", "20", "deg", "polar angle the side cutting edge spans about the shaft axis", {}},
      {"edge_segments", "80", "", "straight segments sampling the spiral side cutting edge (4..5000)", {}},
      {"bevel", "on", "", "edge bevel (sharpening) of the cutting edges", {"on", "off"}},
      {"bevel_angle_deg", "30", "deg", "angle between the bevel face and the plate face (literature estimate 25-35); 0 = no bevel", {}},
      {"bevel_land_mm", "1", "mm", "edge thickness left at the cutting edge (land); 0 = knife edge", {}},
      {"bevel_side", "back", "", "bevelled face: back = the mounting face y = 0 (convex side of the bend), front = the other", {"back", "front"}},
      {"bevel_edges", "both", "", "bevelled cutting edges: side (spiral), sidelong, or both", {"side", "sidelong", "both"}},
  };
  for (auto& t : common_tail()) d.push_back(t);
  return d;
}

std::vector<ParamDef> l_defs() {
  std::vector<ParamDef> d = {
      {"radius", "245", "mm", "rotation radius: largest distance from the shaft (y) axis", {}},
      {"width", "50", "mm", "plate width", {}},
      {"length", "130", "mm", "length of the straight (lengthwise) plate from its inner end to the bending line", {}},
      {"thickness", "8", "mm", "plate thickness", {}},
      {"bend_angle", "90", "deg", "bending angle between lengthwise and sidelong part (L blade: 90)", {}},
      {"bend_radius", "20", "mm", "inner bending radius; at least thickness/2", {}},
      {"end_face_height", "50", "mm", "sidelong part length beyond the curved section", {}},
      {"sweepback", "12", "deg", "sweepback angle of the sidelong part's cutting edge (seed 003: 0-18)", {}},
  };
  for (auto& t : common_tail()) d.push_back(t);
  return d;
}

std::vector<ParamDef> bionic_defs() {
  std::vector<ParamDef> d = it_defs(245);
  d[0].value = "auto";
  d[0].help = "rotation radius (auto: that of the reference IT blade)";
  d.push_back({"reference", "it245", "", "the IT blade it is compared with (sets radius and overall size)", {"it225", "it245", "it260"}});
  d.push_back({"mode", "replace", "", "replace: IT blade with the claw curve as side cutting edge; literal: seed 000's extrude-trim-scale", {"replace", "literal"}});
  d.push_back({"claw_edge", "inner", "", "replace mode: which claw curve becomes the side cutting edge", {"inner", "outer"}});
  d.push_back({"convex_point", "chord", "", "literal mode: F = outer-edge point furthest from the chord, or of largest curvature", {"chord", "curvature"}});
  d.push_back({"trim_offset", "0", "mm", "literal mode: cut line moved from F towards the tip (claw mm)", {}});
  d.push_back({"literal_thickness", "11", "mm", "literal mode: extrusion depth (seed 000: 11 mm)", {}});
  d.push_back({"literal_scale", "length_height", "", "literal mode: scale x and z to the reference (thickness kept), uniform (by height), or per_axis (x, y, z)", {"length_height", "uniform", "per_axis"}});
  return d;
}

}  // namespace

std::vector<std::string> blade_types() { return {"it225", "it245", "it260", "ltype", "bionic"}; }

Params blade_params(const std::string& type) {
  if (it_radius(type) > 0) return Params(type, it_defs(it_radius(type)));
  if (type == "ltype") return Params(type, l_defs());
  if (type == "bionic") return Params(type, bionic_defs());
  throw InputError(fmt::format("unknown blade type '{}' (it225, it245, it260, ltype, bionic)", type));
}

Blade build_blade(const std::string& type, const Params& p, const ClawInput* claw) {
  const std::string what = "blade " + type;
  if (it_radius(type) > 0) return detail::build_it_blade(type, p, what);
  if (type == "ltype") return detail::build_l_blade(p, what);
  if (type == "bionic") {
    Params q = p;
    if (q.is_auto("radius")) q.set("radius", fmt::format("{}", it_radius(q.str("reference"))));
    Blade b = detail::build_bionic(q, claw, what);
    b.params = p;
    b.derived["radius_mm"] = q.num("radius");
    return b;
  }
  throw InputError(fmt::format("unknown blade type '{}' (it225, it245, it260, ltype, bionic)", type));
}

nlohmann::json blade_frame_json() {
  return {{"units", "mm"},
          {"shaft_axis", "y"},
          {"origin", "on the shaft axis, in the blade's mounting plane (y = 0)"},
          {"forward", "+x (travel direction)"},
          {"up", "+z"},
          {"reference_pose", "blade pointing down (-z)"},
          {"rotation_radius", "largest distance of a vertex from the y axis"}};
}

nlohmann::json sidecar(const Blade& b, const geometry::MeshCheck& c, const std::string& mesh_file) {
  const geometry::MassProperties mp = geometry::mass_properties(b.mesh);
  const geometry::Box box = geometry::bounding_box(b.mesh);
  nlohmann::json j;
  j["units"] = "mm (lengths), mm^3 (volume), kg (mass), kg*m^2 (inertia)";
  j["frame"] = blade_frame_json();
  j["type"] = b.type;
  j["name"] = b.name;
  j["hand"] = b.left ? "left" : "right";
  j["parameters"] = b.params.to_json();
  j["derived"] = b.derived;
  if (!mesh_file.empty()) j["mesh_file"] = mesh_file;
  j["rotation_radius_mm"] = b.rotation_radius_mm;
  j["bounding_box_mm"] = {{"min", box.min}, {"max", box.max}, {"size", box.size()}};
  j["volume_mm3"] = mp.volume_mm3;
  j["material"] = "65Mn steel";
  j["density_kg_m3"] = mp.density_kg_m3;
  j["mass_kg"] = mp.mass_kg;
  j["centroid_mm"] = mp.centroid_mm;
  j["inertia_about_origin_kg_m2"] = mp.inertia_origin_kg_m2;
  j["inertia_about_centroid_kg_m2"] = mp.inertia_centroid_kg_m2;
  j["inertia_about_shaft_axis_kg_m2"] = mp.inertia_shaft_kg_m2();
  j["surface_area_mm2"] = c.area_mm2;
  j["vertices"] = c.vertices;
  j["triangles"] = c.triangles;
  j["checks"] = {{"closed", c.closed},
                 {"manifold", c.manifold},
                 {"oriented", c.oriented},
                 {"outward", c.outward},
                 {"self_intersection_free", c.self_intersection_free},
                 {"positive_volume", c.volume_mm3 > 0},
                 {"valid", c.valid()},
                 {"problems", c.problems}};
  return j;
}

void write_blade(const std::filesystem::path& mesh_path, const Blade& b, geometry::MeshFormat f) {
  const geometry::MeshCheck c = geometry::check_mesh(b.mesh);
  geometry::write_mesh(mesh_path, b.mesh, f, b.name);
  std::filesystem::path side = mesh_path;
  side.replace_extension(".json");
  write_file_atomic(side, sidecar(b, c, mesh_path.filename().string()).dump(2) + "\n");
}

}  // namespace biotill::blades
