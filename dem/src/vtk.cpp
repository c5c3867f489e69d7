// VTK XML PolyData writer (VTK file formats, "XML File Formats", appended
// raw data: each array is a UInt64 byte count followed by the bytes, offsets
// counted from the byte after '_').
#include "biotill/dem/vtk.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <cstring>
#include <fstream>

#include "biotill/common/atomic_write.hpp"
#include "biotill/common/error.hpp"

namespace biotill::dem {

namespace {
const char* byte_order() {
  const std::uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b ? "LittleEndian" : "BigEndian";
}

struct Appended {
  std::string xml, data;
  template <class T>
  void array(const char* section_indent, const char* type, const std::string& name, int comps,
             const std::vector<T>& v) {
    xml += fmt::format("{}<DataArray type=\"{}\"{} NumberOfComponents=\"{}\" format=\"appended\" offset=\"{}\"/>\n",
                       section_indent, type, name.empty() ? "" : " Name=\"" + name + "\"", comps, data.size());
    const std::uint64_t bytes = v.size() * sizeof(T);
    data.append(reinterpret_cast<const char*>(&bytes), sizeof(bytes));
    data.append(reinterpret_cast<const char*>(v.data()), bytes);
  }
};

void write_vtp(const std::filesystem::path& path, const std::string& piece_attrs, const std::string& body,
               const std::string& data) {
  std::string out = fmt::format(
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"{}\" "
      "header_type=\"UInt64\">\n  <PolyData>\n    <Piece {}>\n{}    </Piece>\n  </PolyData>\n"
      "  <AppendedData encoding=\"raw\">\n_",
      byte_order(), piece_attrs, body);
  out += data;
  out += "\n  </AppendedData>\n</VTKFile>\n";
  write_file_atomic(path, out);
}

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> f;
  f.reserve(3 * v.size());
  for (const Vec3& q : v) f.insert(f.end(), {q.x, q.y, q.z});
  return f;
}
}  // namespace

void write_particles_vtp(const std::filesystem::path& path, const Simulation& sim) {
  const Particles& p = sim.particles();
  const std::size_t n = p.size();
  std::vector<Vec3> x(n), v(n), w(n);
  std::vector<double> r(n);
  std::vector<std::int64_t> id(n), conn(n), off(n);
  std::vector<std::int32_t> mat(n);
  for (std::size_t k = 0; k < n; ++k) {  // id order: point k is particle id k in every snapshot
    const int i = sim.index_of(std::int64_t(k));
    x[k] = p.x[i];
    v[k] = p.v[i];
    w[k] = p.w[i];
    r[k] = p.radius[i];
    id[k] = p.id[i];
    mat[k] = p.type[i];
    conn[k] = std::int64_t(k);
    off[k] = std::int64_t(k + 1);
  }
  Appended a;
  a.xml += "      <PointData Scalars=\"radius_m\" Vectors=\"velocity_m_s\">\n";
  a.array("        ", "Float64", "radius_m", 1, r);
  a.array("        ", "Float64", "velocity_m_s", 3, flat(v));
  a.array("        ", "Float64", "angular_velocity_rad_s", 3, flat(w));
  a.array("        ", "Int64", "id", 1, id);
  a.array("        ", "Int32", "material", 1, mat);
  a.xml += "      </PointData>\n      <Points>\n";
  a.array("        ", "Float64", "position_m", 3, flat(x));
  a.xml += "      </Points>\n      <Verts>\n";
  a.array("        ", "Int64", "connectivity", 1, conn);
  a.array("        ", "Int64", "offsets", 1, off);
  a.xml += "      </Verts>\n";
  write_vtp(path,
            fmt::format("NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
                        "NumberOfPolys=\"0\"",
                        n, n),
            a.xml, a.data);
}

void write_mesh_vtp(const std::filesystem::path& path, const MeshWall& mesh) {
  const std::size_t nt = mesh.num_triangles();
  std::vector<std::int64_t> conn, off;
  conn.reserve(3 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    for (int k : mesh.triangle(int(t))) conn.push_back(k);
    off.push_back(std::int64_t(3 * (t + 1)));
  }
  Appended a;
  if (mesh.tracks_loads()) {  // per triangle: ParaView colours the surface by them
    const MeshLoads& L = mesh.loads();
    std::vector<double> sn(nt), st(nt), wd(nt);
    for (std::size_t t = 0; t < nt; ++t) {
      sn[t] = L.normal_stress(int(t));
      st[t] = L.shear_stress(int(t));
      wd[t] = L.wear_depth(int(t));
    }
    a.xml += "      <CellData Scalars=\"wear_depth_m\">\n";
    a.array("        ", "Float64", "normal_stress_Pa", 1, sn);
    a.array("        ", "Float64", "shear_stress_Pa", 1, st);
    a.array("        ", "Float64", "wear_depth_m", 1, wd);
    a.xml += "      </CellData>\n";
  }
  a.xml += "      <Points>\n";
  a.array("        ", "Float64", "position_m", 3, flat(mesh.vertices()));
  a.xml += "      </Points>\n      <Polys>\n";
  a.array("        ", "Int64", "connectivity", 1, conn);
  a.array("        ", "Int64", "offsets", 1, off);
  a.xml += "      </Polys>\n";
  write_vtp(path,
            fmt::format("NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
                        "NumberOfPolys=\"{}\"",
                        mesh.vertices().size(), nt),
            a.xml, a.data);
}

void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries) {
  std::string out = fmt::format(
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"{}\">\n  <Collection>\n",
      byte_order());
  for (const auto& e : entries)
    out += fmt::format("    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time_s, e.file);
  out += "  </Collection>\n</VTKFile>\n";
  write_file_atomic(path, out);
}

}  // namespace biotill::dem
