// Deck bonds and mesh wear: bonds formed on a lattice (count by
// connectivity), their time-series columns; a sliding bonded raft wears a
// plate (wear > 0, VTK cell arrays, triangles CSV = time-series total, group
// sums); kill + resume is bitwise the straight run; bad keys are named.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bed.hpp"
#include "biotill/common/csv.hpp"
#include "biotill/common/error.hpp"
#include "biotill/dem/deck.hpp"
#include "biotill/dem/run.hpp"

using namespace biotill::dem;
namespace fs = std::filesystem;

namespace {
struct TempDir {
  fs::path p = fs::temp_directory_path() / ("biotill_deck_bw_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(p); }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(p, ec);
  }
};
const fs::path& dir() {
  static const TempDir d;
  return d.p;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Seed 001 Table 2 bond values between soil particles.
const std::string kBonds = R"(bonds:
  - materials: [soil, soil]
    normal_stiffness: 2.4e6
    shear_stiffness: 1.7e6
    critical_normal_stress: 2.35e5
    critical_shear_stress: 1.86e5
)";

const std::string kMaterials = R"(materials:
  - name: soil
    density: 2600
    shear_modulus: 1.82e6
    poisson_ratio: 0.37
  - name: steel
    density: 7865
    shear_modulus: 7.9e10
    poisson_ratio: 0.3
contacts:
  - materials: [soil, soil]
    friction: 0.5
  - materials: [soil, steel]
    friction: 0.5
templates:
  - name: s4
    material: soil
    radius: 0.004
)";

// A 5 x 4 x 2 cubic lattice of 8 mm spheres (the region fits exactly that).
std::string lattice_deck(const std::string& bonds) {
  return "duration: 0.001\n" + kMaterials + R"(insertions:
  - template: s4
    region: {type: box, min: [0, 0, 0], max: [0.0405, 0.0325, 0.0165]}
    count: 40
    placement: lattice
walls:
  - {type: box, min: [-0.01, -0.01, -0.01], max: [0.06, 0.05, 0.05], material: steel}
)" + bonds;
}

// 0.1 m square plate at z = 0 (metres), normal +z, 4 triangles: 0, 1 at
// x < 0.05, 2, 3 at x > 0.05.
const char* kPlate =
    "v 0 0 0\nv 0.05 0 0\nv 0.05 0.1 0\nv 0 0.1 0\nv 0.1 0 0\nv 0.1 0.1 0\n"
    "f 1 2 3\nf 1 3 4\nf 2 5 6\nf 2 6 3\n";

// A bonded 5 x 4 raft of spheres resting on the plate, sliding at 0.5 m/s
// in +x: 200 steps of 5e-5 s, 13.5 .. 45.5 mm in x at the start.
std::string sliding_deck(const std::string& mesh_extra = "    wear_constant: 1.4e-7\n"
                                                          "    groups:\n"
                                                          "      - {name: front, triangles: [0, 1]}\n"
                                                          "      - {name: rear, triangles: [2, 3]}\n",
                         const std::string& bonds = kBonds) {
  return R"(duration: 0.01
seed: 2
time_step: {dt: 5.0e-5}
outputs: {timeseries_interval: 5.0e-4, vtk_interval: 0.005, checkpoint_interval: 0.005}
)" + kMaterials + R"(insertions:
  - template: s4
    region: {type: box, min: [0.0095, 0.0095, 0], max: [0.052, 0.044, 0.0085]}
    count: 20
    placement: lattice
    velocity: [0.5, 0, 0]
meshes:
  - file: plate.obj
    unit: m
    allow_open: true
    material: steel
)" + mesh_extra + bonds;
}

Deck parsed(const std::string& text) {
  std::ofstream(dir() / "plate.obj") << kPlate;
  return parse_deck(text, (dir() / "d.yaml").string());
}
std::string error_of(const std::string& text) {
  try {
    parsed(text);
  } catch (const biotill::InputError& e) {
    return e.what();
  }
  return "(no error)";
}
#define EXPECT_HAS(msg, part) EXPECT_NE((msg).find(part), std::string::npos) << (msg)

RunOptions options(const Deck& d, const fs::path& out) {
  RunOptions o;
  o.duration_s = d.duration_s;
  o.timeseries_interval_s = d.outputs.timeseries_interval_s;
  o.vtk_interval_s = d.outputs.vtk_interval_s;
  o.checkpoint_interval_s = d.outputs.checkpoint_interval_s;
  o.out_dir = out.string();
  for (const auto& m : d.meshes) o.mesh_names.push_back(fs::path(m.file).stem().string());
  return o;
}
}  // namespace

TEST(DeckBonds, LatticeNeighboursAreBondedOnce) {
  const Deck d = parsed(lattice_deck(kBonds));
  ASSERT_EQ(d.bonds.size(), 1u);
  EXPECT_EQ(d.bonds[0].params.normal_stiffness, 2.4e6);
  EXPECT_EQ(d.bonds[0].params.critical_shear_stress, 1.86e5);
  EXPECT_EQ(d.bonds[0].params.radius_multiplier, 1.0);  // default
  EXPECT_EQ(d.bonds[0].formation_gap_m, 0.0);
  const auto sim = build_simulation(d);
  ASSERT_EQ(sim->particles().size(), 40u);
  // Touching = the 6 face neighbours of a cubic lattice: (nx-1) ny nz + nx (ny-1) nz + nx ny (nz-1).
  EXPECT_EQ(sim->bonds().size(), std::size_t(4 * 4 * 2 + 5 * 3 * 2 + 5 * 4 * 1));  // 82
  EXPECT_EQ(sim->num_broken_bonds(), 0u);
}

TEST(DeckBonds, FormationGapAlsoBondsFaceDiagonals) {
  // Face diagonals are a sqrt 2 - 2r = 3.31 mm apart, body diagonals 5.86 mm.
  const std::string text = lattice_deck(kBonds + "    formation_gap: 0.0035\n    radius_multiplier: 0.5\n");
  // Bond candidates come from the neighbour list: the gap must fit the skin.
  try {
    build_simulation(parsed(text));
    ADD_FAILURE() << "no error for a formation gap wider than the skin";
  } catch (const biotill::InputError& e) {
    EXPECT_HAS(std::string(e.what()), "key 'bonds[0].formation_gap': 0.003500 m exceeds the neighbour skin 0.002000 m");
  }
  const Deck d = parsed("neighbour: {skin: 0.004}\n" + text);
  EXPECT_EQ(d.bonds[0].formation_gap_m, 0.0035);
  EXPECT_EQ(d.bonds[0].params.radius_multiplier, 0.5);
  const auto sim = build_simulation(d);
  // 82 face neighbours + face diagonals: xy 2*4*3*2, xz 2*4*1*4, yz 2*3*1*5.
  EXPECT_EQ(sim->bonds().size(), std::size_t(82 + 48 + 32 + 30));
}

TEST(DeckBonds, NoBondsSectionNoBondsNoColumns) {
  const Deck d = parsed(sliding_deck("    wear_constant: 1.4e-7\n", ""));
  const auto sim = build_simulation(d);
  EXPECT_TRUE(sim->bonds().empty());
  const fs::path out = dir() / "nobonds";
  RunOptions o = options(d, out);
  o.max_steps = 20;
  run_simulation(*sim, o);
  const auto ts = biotill::read_numeric_csv(out / "timeseries.csv");
  for (const auto& c : ts.columns) EXPECT_EQ(c.find("bonds"), std::string::npos) << c;
  EXPECT_NO_THROW(ts.column("plate_wear_m3"));
}

TEST(DeckWear, SlidingRaftWearsThePlateAndOutputsAgree) {
  const Deck d = parsed(sliding_deck());
  ASSERT_TRUE(d.meshes[0].track_loads);
  EXPECT_EQ(d.meshes[0].wear_constant, 1.4e-7);
  ASSERT_EQ(d.meshes[0].groups.size(), 2u);
  const auto sim = build_simulation(d);
  EXPECT_EQ(sim->bonds().size(), std::size_t(4 * 4 + 5 * 3));  // 31, one layer
  const fs::path out = dir() / "slide";
  const RunSummary s = run_simulation(*sim, options(d, out));
  ASSERT_TRUE(s.completed);
  EXPECT_EQ(s.end_step, 200);

  const auto ts = biotill::read_numeric_csv(out / "timeseries.csv");
  ASSERT_EQ(ts.rows.size(), 20u);
  const auto wear = ts.values("plate_wear_m3"), sn = ts.values("plate_mean_normal_stress_Pa");
  const auto front = ts.values("plate_front_wear_m3"), rear = ts.values("plate_rear_wear_m3");
  const auto intact = ts.values("bonds_intact"), broken = ts.values("bonds_broken");
  for (std::size_t k = 1; k < wear.size(); ++k) EXPECT_GE(wear[k], wear[k - 1]);  // wear only grows
  const double total = wear.back();
  // Order of magnitude: alpha_s x weight x slid distance = 1.4e-7 * 20 m g * ~5 mm.
  const double weight = 20 * 2600 * 4.0 / 3.0 * M_PI * 0.004 * 0.004 * 0.004 * 9.81;
  EXPECT_GT(total, 0.2 * 1.4e-7 * weight * 0.005);
  EXPECT_LT(total, 2.0 * 1.4e-7 * weight * 0.005);
  // The raft rests on the plate: mean normal stress ~ weight / plate area (0.01 m^2).
  EXPECT_GT(sn.back(), 0.3 * weight / 0.01);
  EXPECT_LT(sn.back(), 3.0 * weight / 0.01);
  EXPECT_NEAR(front.back() + rear.back(), total, 1e-9 * total);  // the groups cover the plate
  EXPECT_GT(front.back(), 0.0);
  for (std::size_t k = 0; k < intact.size(); ++k) EXPECT_EQ(intact[k] + broken[k], 31.0);

  // Per-triangle table: sums to the time-series total; depth = volume / area.
  const auto tri = biotill::read_numeric_csv(out / "plate_triangles.csv");
  ASSERT_EQ(tri.rows.size(), 4u);
  double sum = 0, area = 0;
  for (const auto& r : tri.rows) {
    sum += r[tri.column("wear_volume_m3")];
    area += r[tri.column("area_m2")];
    EXPECT_NEAR(r[tri.column("wear_depth_m")], r[tri.column("wear_volume_m3")] / r[tri.column("area_m2")],
                1e-9 * r[tri.column("wear_depth_m")] + 1e-30);
    EXPECT_GE(r[tri.column("mean_normal_stress_Pa")], 0.0);
  }
  EXPECT_NEAR(sum, total, 1e-9 * total);
  EXPECT_NEAR(area, 0.01, 1e-12);
  EXPECT_GT(tri.rows[0][tri.column("mean_shear_stress_Pa")] + tri.rows[1][tri.column("mean_shear_stress_Pa")], 0);

  // Mesh snapshots carry the cell arrays; particles' do not.
  const std::string vtp = slurp(out / "plate_000002.vtp");
  EXPECT_HAS(vtp, "<CellData Scalars=\"wear_depth_m\">");
  for (const char* a : {"normal_stress_Pa", "shear_stress_Pa", "wear_depth_m"})
    EXPECT_HAS(vtp, std::string("Name=\"") + a + "\" NumberOfComponents=\"1\"");
  EXPECT_EQ(slurp(out / "particles_000002.vtp").find("CellData"), std::string::npos);
}

TEST(DeckWear, ResumeWithBondsAndWearIsBitwiseTheStraightRun) {
  const Deck d = parsed(sliding_deck());
  const fs::path da = dir() / "straight", db = dir() / "killed";
  auto a = build_simulation(d);
  run_simulation(*a, options(d, da));
  {
    auto b = build_simulation(d);
    RunOptions o = options(d, db);
    o.max_steps = 130;  // a kill 30 steps past the checkpoint at step 100
    run_simulation(*b, o);
  }
  auto c = build_simulation(d);
  RunOptions o = options(d, db);
  o.resume = true;
  const RunSummary s = run_simulation(*c, o);
  EXPECT_EQ(s.start_step, 100);
  EXPECT_TRUE(s.completed);
  EXPECT_EQ(dem_test::state_difference(*a, *c), "");
  EXPECT_GT(c->mesh(0).loads().wear_volume(0) + c->mesh(0).loads().wear_volume(1), 0.0);
  EXPECT_EQ(slurp(da / "timeseries.csv"), slurp(db / "timeseries.csv"));
  EXPECT_EQ(slurp(da / "plate_triangles.csv"), slurp(db / "plate_triangles.csv"));
  EXPECT_EQ(slurp(da / "plate_000002.vtp"), slurp(db / "plate_000002.vtp"));
}

TEST(DeckBondsWear, BadKeysAreNamed) {
  // Misspelt keys get suggestions through the registry.
  std::string e = error_of(lattice_deck(kBonds + "    radius_multiplyer: 1\n"));
  EXPECT_HAS(e, "unknown key 'bonds[0].radius_multiplyer' (did you mean 'radius_multiplier'?)");
  e = error_of(sliding_deck("    wear_konstant: 1e-7\n"));
  EXPECT_HAS(e, "unknown key 'meshes[0].wear_konstant' (did you mean 'wear_constant'?)");
  e = error_of(sliding_deck("    groups:\n      - {name: a, triangle: [0]}\n    track_loads: true\n"));
  EXPECT_HAS(e, "did you mean 'triangles'?");
  // Values.
  std::string bad = kBonds;
  bad.replace(bad.find("2.35e5"), 6, "-1");
  e = error_of(lattice_deck(bad));
  EXPECT_HAS(e, "key 'bonds[0].critical_normal_stress': must be > 0 Pa");
  e = error_of(lattice_deck(kBonds + "    formation_gap: -0.001\n"));
  EXPECT_HAS(e, "key 'bonds[0].formation_gap': must be >= 0 m");
  bad = kBonds;
  bad.replace(bad.find("[soil, soil]"), 12, "[soil, clay]");
  e = error_of(lattice_deck(bad));
  EXPECT_HAS(e, "key 'bonds[0].materials': material 'clay' is not defined in materials (defined: soil, steel)");
  bad = kBonds;
  bad.replace(bad.find("[soil, soil]"), 12, "[soil, steel]");
  e = error_of(lattice_deck(bad));
  EXPECT_HAS(e, "key 'bonds[0].materials': material 'steel' is used by no particle template");
  bad = kBonds;
  bad.replace(bad.find("    shear_stiffness: 1.7e6\n"), 27, "");
  e = error_of(lattice_deck(bad));
  EXPECT_HAS(e, "key 'bonds[0].shear_stiffness': missing (required)");
  e = error_of(sliding_deck("    wear_constant: -1e-7\n"));
  EXPECT_HAS(e, "key 'meshes[0].wear_constant': must be >= 0");
  e = error_of(sliding_deck("    wear_constant: 1e-7\n    track_loads: false\n"));
  EXPECT_HAS(e, "key 'meshes[0].track_loads': is false but wear_constant is given");
  e = error_of(sliding_deck("    track_loads: true\n    groups:\n      - {name: a, triangles: [0, 4]}\n"));
  EXPECT_HAS(e, "key 'meshes[0].groups[0].triangles': triangle 4 out of range: the mesh file has 4 triangles");
  e = error_of(sliding_deck("    track_loads: true\n    groups:\n      - {name: a b, triangles: [0]}\n"));
  EXPECT_HAS(e, "key 'meshes[0].groups[0].name': 'a b' must be letters, digits");
  e = error_of(sliding_deck("    groups:\n      - {name: a, triangles: [0]}\n"));
  EXPECT_HAS(e, "key 'meshes[0].groups': need track_loads: true or a wear_constant");
  // Out of the usual range: a warning naming the key (a unit slip).
  const Deck d = parsed(sliding_deck("    wear_constant: 0.01\n"));
  ASSERT_FALSE(d.warnings.empty());
  EXPECT_HAS(d.warnings.front(), "key 'meshes[0].wear_constant': value 0.01 1/Pa is outside the usual range");
}
