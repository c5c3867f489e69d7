// biotill mesh-check FILE: the checks a DEM wall mesh must pass and its mass
// properties; exit 2 when the mesh is invalid.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

#include "biotill/common/error.hpp"
#include "biotill/geometry/checks.hpp"
#include "biotill/geometry/mesh_io.hpp"
#include "commands.hpp"
#include "number_checks.hpp"

namespace biotill::cli {

namespace {

struct MeshCheckArgs {
  std::string file;
  double density = geometry::kSteel65MnDensity;
  bool json = false;
};

Runner setup_mesh_check(CLI::App& sub) {
  auto a = std::make_shared<MeshCheckArgs>();
  sub.add_option("file", a->file, "Mesh file (STL, OBJ, PLY or any format assimp reads), millimetres")->required();
  sub.add_option("--density", a->density, "Material density for the mass, kg/m^3 (65Mn steel: 7850)")
      ->check(positive());
  sub.add_flag("--json", a->json, "Print the report as JSON instead of text");
  return [a]() -> int {
    const geometry::TriMesh m = geometry::read_mesh(a->file);
    const geometry::MeshCheck c = geometry::check_mesh(m);
    const geometry::MassProperties mp = geometry::mass_properties(m, a->density);
    const geometry::Box b = geometry::bounding_box(m);
    const double R = geometry::max_radius_about_y(m);
    if (a->json) {
      nlohmann::json j = {{"file", a->file}, {"vertices", c.vertices}, {"triangles", c.triangles},
                          {"closed", c.closed}, {"manifold", c.manifold}, {"oriented", c.oriented},
                          {"outward", c.outward}, {"self_intersection_free", c.self_intersection_free},
                          {"components", c.components}, {"volume_mm3", c.volume_mm3}, {"area_mm2", c.area_mm2},
                          {"mass_kg", mp.mass_kg}, {"density_kg_m3", a->density}, {"centroid_mm", mp.centroid_mm},
                          {"inertia_about_origin_kg_m2", mp.inertia_origin_kg_m2},
                          {"inertia_about_shaft_axis_kg_m2", mp.inertia_shaft_kg_m2()},
                          {"radius_from_y_axis_mm", R}, {"bbox_min_mm", b.min}, {"bbox_max_mm", b.max},
                          {"valid", c.valid()}, {"problems", c.problems}};
      std::cout << j.dump(2) << "\n";
    } else {
      auto yn = [](bool v) { return v ? "yes" : "NO"; };
      std::cout << fmt::format("{}: {} vertices, {} triangles\n", a->file, c.vertices, c.triangles)
                << fmt::format("  closed                 {} ({} boundary edges)\n", yn(c.closed), c.boundary_edges)
                << fmt::format("  2-manifold             {} ({} non-manifold edges, {} vertices)\n", yn(c.manifold),
                               c.nonmanifold_edges, c.nonmanifold_vertices)
                << fmt::format("  consistently oriented  {}\n", yn(c.oriented))
                << fmt::format("  self-intersection-free {}\n",
                               c.self_intersection_checked ? yn(c.self_intersection_free) : "not checked")
                << fmt::format("  outward                {}\n", yn(c.outward))
                << fmt::format("  volume                 {:.6g} mm^3 ({} components)\n", c.volume_mm3, c.components)
                << fmt::format("  mass                   {:.6g} kg at {} kg/m^3\n", mp.mass_kg, a->density)
                << fmt::format("  centroid               ({:.4f}, {:.4f}, {:.4f}) mm\n", mp.centroid_mm[0],
                               mp.centroid_mm[1], mp.centroid_mm[2])
                << fmt::format("  inertia about shaft y  {:.6g} kg m^2\n", mp.inertia_shaft_kg_m2())
                << fmt::format("  max radius from y axis {:.4f} mm\n", R)
                << fmt::format("  bounding box           ({:.3f}, {:.3f}, {:.3f}) .. ({:.3f}, {:.3f}, {:.3f}) mm\n",
                               b.min[0], b.min[1], b.min[2], b.max[0], b.max[1], b.max[2]);
      std::cout << (c.valid() ? "valid\n" : "INVALID\n");
    }
    if (!c.valid()) {
      std::string all;
      for (const auto& p : c.problems) all += (all.empty() ? "" : "; ") + p;
      throw InputError(fmt::format("{}: invalid mesh: {}", a->file, all));
    }
    return 0;
  };
}

}  // namespace

BIOTILL_REGISTER_COMMAND("mesh-check", "Check a mesh (closed, manifold, outward, no self-intersections) and print "
                         "its volume, mass and inertia", 43, setup_mesh_check);

}  // namespace biotill::cli
