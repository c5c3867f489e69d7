// YAML decks: the sample deck, the builder, and one test per kind of bad
// input asserting its message (key path, suggestion, line number).
#include <gtest/gtest.h>

#include <cmath>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "biotill/common/error.hpp"
#include "biotill/dem/deck.hpp"
#include "biotill/dem/timestep.hpp"

using namespace biotill::dem;
namespace fs = std::filesystem;

namespace {
// Line 5 is materials[0].density (the line-number test relies on it).
const std::string kBase = R"(duration: 0.01
seed: 3
materials:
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
    restitution: 0.22
    friction: 0.65
  - materials: [soil, steel]
    restitution: 0.36
templates:
  - name: s8
    material: soil
    radius: 0.004
    size: {distribution: uniform, min: 0.95, max: 1.05}
insertions:
  - template: s8
    region: {type: box, min: [0, 0, 0], max: [0.1, 0.1, 0.1]}
    count: 200
walls:
  - type: box
    min: [0, 0, 0]
    max: [0.1, 0.1, 0.2]
    material: steel
)";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

// Folder for mesh files, next to the deck name used in messages; removed at exit.
struct TempDir {
  fs::path p = fs::temp_directory_path() / ("biotill_deck_test_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(p); }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(p, ec);
  }
};
fs::path dir() {
  static const TempDir d;
  return d.p;
}
std::string deck_name() { return (dir() / "t.yaml").string(); }
void write(const std::string& name, const std::string& text) { std::ofstream(dir() / name) << text; }

// 10 mm cube at the origin (mm), outward; an open square; three triangles on one edge.
const char* kCube =
    "v 0 0 0\nv 10 0 0\nv 10 10 0\nv 0 10 0\nv 0 0 10\nv 10 0 10\nv 10 10 10\nv 0 10 10\n"
    "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 4 8 7\nf 4 7 3\nf 1 5 8\nf 1 8 4\n"
    "f 2 3 7\nf 2 7 6\n";
const char* kPlate = "v 0 0 0\nv 10 0 0\nv 10 10 0\nv 0 10 0\nf 1 2 3\nf 1 3 4\n";
const char* kFin = "v 0 0 0\nv 10 0 0\nv 5 5 0\nv 5 -5 0\nv 5 0 5\nf 1 2 3\nf 2 1 4\nf 1 2 5\n";

std::string with_mesh(const std::string& file, const std::string& extra = "") {
  return kBase + "meshes:\n  - file: " + file + "\n    material: steel\n    offset: [1, 1, 1]\n" + extra;
}

std::string error_of(const std::string& text) {
  try {
    parse_deck(text, deck_name());
  } catch (const biotill::InputError& e) {
    return e.what();
  }
  return "(no error)";
}
#define EXPECT_HAS(msg, part) EXPECT_NE((msg).find(part), std::string::npos) << (msg)
}  // namespace

TEST(Deck, SampleDeckLoadsAndBuilds) {
  const std::string path = std::string(BIOTILL_SOURCE_DIR) + "/samples/dem/soil_bin_blade.yaml";
  const Deck d = load_deck(path);
  EXPECT_TRUE(d.warnings.empty()) << d.warnings.front();
  EXPECT_EQ(d.threads, 2);
  EXPECT_EQ(d.duration_s, 0.5);
  EXPECT_EQ(d.outputs.vtk_interval_s, 0.01);
  ASSERT_EQ(d.materials.size(), 2u);
  const double E = 2 * 1.82e6 * 1.37;  // E = 2G(1 + nu)
  EXPECT_DOUBLE_EQ(d.materials[0].youngs_modulus, E);
  EXPECT_DOUBLE_EQ(d.materials[0].yield_strength, 41402);
  ASSERT_EQ(d.contacts.size(), 2u);
  EXPECT_EQ(d.contacts[0].spec.normal, NormalModel::hysteretic_spring);
  EXPECT_EQ(d.contacts[0].spec.cohesion, CohesionModel::edem_linear_v1);
  EXPECT_EQ(d.contacts[1].spec.rolling, RollingModel::edem_standard);
  EXPECT_DOUBLE_EQ(d.contacts[1].spec.cohesion_energy_density, 2142);
  // dt = 0.2 T_R of the smallest particle (0.95 x 4 mm).
  EXPECT_DOUBLE_EQ(d.dt_s, 0.2 * rayleigh_time(0.95 * 0.004, 2600, E, 0.37));
  // The plate, x in [-30, 30] mm, offset to 0.13 m.
  ASSERT_EQ(d.meshes.size(), 1u);
  double xmin = 1e9, xmax = -1e9;
  for (const auto& v : d.meshes[0].vertices) xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x);
  EXPECT_NEAR(xmin, 0.10, 1e-12);
  EXPECT_NEAR(xmax, 0.16, 1e-12);
  EXPECT_DOUBLE_EQ(d.meshes[0].omega_rad_s, 250 * 2 * M_PI / 60);
  EXPECT_DOUBLE_EQ(d.meshes[0].omega_at(0.025), 0.5 * 250 * 2 * M_PI / 60);  // half-way up the ramp
  EXPECT_EQ(d.meshes[0].velocity.x, 0.25);

  const auto sim = build_simulation(d);
  EXPECT_EQ(sim->particles().size(), 3000u);
  EXPECT_EQ(sim->num_planes(), 6u);
  EXPECT_EQ(sim->num_meshes(), 1u);
  EXPECT_EQ(sim->dt(), d.dt_s);
  EXPECT_EQ(sim->threads(), 2);
  // It runs: 50 steps of settling under gravity keep every particle in the bin.
  sim->set_threads(1);  // OpenMP threads spin on a shared 2-core test machine
  sim->run(50);
  EXPECT_NEAR(sim->time(), 50 * d.dt_s, 1e-15);
  for (const auto& x : sim->particles().x) {
    EXPECT_GT(x.z, 0.0);
    EXPECT_LT(x.z, 0.1);
  }
}

TEST(Deck, SameSeedSameParticlesOtherSeedDifferent) {
  const Deck a = parse_deck(kBase, deck_name());
  const auto s1 = build_simulation(a), s2 = build_simulation(a);
  const auto s3 = build_simulation(parse_deck(replaced(kBase, "seed: 3", "seed: 4"), deck_name()));
  ASSERT_EQ(s1->particles().size(), 200u);
  bool differs = false;
  for (std::size_t i = 0; i < 200; ++i) {
    EXPECT_EQ(s1->particles().x[i].x, s2->particles().x[i].x);
    EXPECT_EQ(s1->particles().radius[i], s2->particles().radius[i]);
    differs = differs || s1->particles().x[i].x != s3->particles().x[i].x;
  }
  EXPECT_TRUE(differs);
}

TEST(Deck, BulkDensityInsertsThatMass) {
  const Deck d = parse_deck(replaced(kBase, "count: 200", "bulk_density: 300"), deck_name());
  const auto sim = build_simulation(d);
  double m = 0;
  for (double x : sim->particles().mass) m += x;
  // 300 kg/m^3 x 1 litre = 0.3 kg, overshot by less than one particle.
  EXPECT_GE(m, 0.3);
  EXPECT_LT(m, 0.3 + 2600 * 4.0 / 3.0 * M_PI * std::pow(1.05 * 0.004, 3));
}

TEST(Deck, MeshRotatesAndTranslatesSuperposed) {
  write("cube.obj", kCube);
  const std::string text = with_mesh("cube.obj",
                                     "    rotation: {point: [1, 1, 1], axis: [0, 0, 1], rpm: 60}\n"
                                     "    translation: {velocity: [0.1, 0, 0]}\n");
  const Deck d = parse_deck(replaced(text, "duration: 0.01", "duration: 0.01\ntime_step: {dt: 1e-5}"),
                            deck_name());
  auto sim = build_simulation(d);
  // Vertex 1 (10, 0, 0) mm -> (1.01, 1, 1) m; after t: c + v t + Rz(w t)(p - c), w = 2 pi rad/s.
  sim->run(1000);
  const double t = sim->time(), w = 2 * M_PI;
  const Vec3 p = sim->mesh(0).vertices()[1];
  EXPECT_NEAR(p.x, 1 + 0.1 * t + 0.01 * std::cos(w * t), 1e-12);
  EXPECT_NEAR(p.y, 1 + 0.01 * std::sin(w * t), 1e-12);
  EXPECT_NEAR(p.z, 1.0, 1e-12);
}

TEST(Deck, UnknownKeySuggestsTheClosest) {
  const std::string m = error_of(replaced(kBase, "restitution: 0.22", "restitusion: 0.22"));
  EXPECT_HAS(m, "t.yaml:14: unknown key 'contacts[0].restitusion' (did you mean 'restitution'?)");
  const std::string top = error_of(replaced(kBase, "seed: 3", "sead: 3"));
  EXPECT_HAS(top, "unknown key 'sead' (did you mean 'seed'?)");
  const std::string far = error_of(replaced(kBase, "seed: 3", "colour: red"));
  EXPECT_HAS(far, "unknown key 'colour' (valid here: duration, seed,");
}

TEST(Deck, WrongTypeNamesLineAndKey) {
  const std::string m = error_of(replaced(kBase, "density: 2600", "density: abc"));
  EXPECT_HAS(m, "t.yaml:5: key 'materials[0].density': expected a number, got 'abc'");
  EXPECT_HAS(error_of(replaced(kBase, "count: 200", "count: many")),
             "t.yaml:26: key 'insertions[0].count': expected an integer, got 'many'");
  EXPECT_HAS(error_of(replaced(kBase, "max: [0.1, 0.1, 0.2]", "max: [0.1, 0.2]")),
             "key 'walls[0].max': expected a list of 3 numbers");
  EXPECT_HAS(error_of(replaced(kBase, "- materials: [soil, soil]\n    restitution: 0.22",
                               "- materials: [soil, soil]\n    normal: hertzz\n    restitution: 0.22")),
             "key 'contacts[0].normal': 'hertzz' is not one of: hertz | hooke");
}

TEST(Deck, MissingMaterialIsNamed) {
  EXPECT_HAS(error_of(replaced(kBase, "materials: [soil, steel]", "materials: [soil, clay]")),
             "key 'contacts[1].materials': material 'clay' is not defined in materials (defined: soil, steel)");
  EXPECT_HAS(error_of(replaced(kBase, "material: soil", "material: loam")),
             "t.yaml:20: key 'templates[0].material': material 'loam' is not defined in materials");
  EXPECT_HAS(error_of(replaced(kBase, "template: s8", "template: s9")),
             "key 'insertions[0].template': template 's9' is not defined in templates (defined: s8)");
}

TEST(Deck, PairWithoutContactLaw) {
  const std::string m = error_of(replaced(kBase, "  - materials: [soil, steel]\n    restitution: 0.36\n", ""));
  EXPECT_HAS(m, "t.yaml: material pair (soil, steel) has no contact law");
}

TEST(Deck, ContactValuesCheckedAgainstTheEngine) {
  EXPECT_HAS(error_of(replaced(kBase, "restitution: 0.22", "restitution: 1.5")),
             "t.yaml:13: key 'contacts[0]': contact 'soil'-'soil': restitution = 1.500000 must be in (0, 1]");
  // hysteretic_spring needs yield strengths.
  EXPECT_HAS(error_of(replaced(kBase, "restitution: 0.22", "normal: hysteretic_spring\n    restitution: 0.22")),
             "hysteretic_spring needs yield_strength > 0 on both materials");
}

TEST(Deck, OutOfRangeValueWarnsNamingTheKey) {
  // 1.82 Pa where 1.82e6 Pa was meant.
  const Deck d = parse_deck(replaced(kBase, "shear_modulus: 1.82e6", "shear_modulus: 1.82"), deck_name());
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_HAS(d.warnings[0], "t.yaml:6: key 'materials[0].shear_modulus': value 1.82 Pa is outside the usual range "
                            "100000 – 5e+11 Pa");
  EXPECT_TRUE(parse_deck(kBase, deck_name()).warnings.empty());
}

TEST(Deck, TimeStepAboveStabilityLimit) {
  const double E = 2 * 1.82e6 * 1.37;
  const double tr = rayleigh_time(0.95 * 0.004, 2600, E, 0.37);
  char buf[64];
  std::snprintf(buf, sizeof buf, "time_step: {dt: %.17g}\n", 1.1 * tr);
  EXPECT_HAS(error_of(kBase + buf), "key 'time_step.dt': ");
  EXPECT_HAS(error_of(kBase + buf), "exceeds the Rayleigh time");
  std::snprintf(buf, sizeof buf, "time_step: {dt: %.17g}\n", 0.6 * tr);
  const Deck d = parse_deck(kBase + buf, deck_name());
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_HAS(d.warnings[0], "is 0.6 of the Rayleigh time");
  EXPECT_HAS(d.warnings[0], "usual fraction is 0.2 - 0.4");
  EXPECT_DOUBLE_EQ(d.dt_s, 0.6 * tr);
  EXPECT_NEAR(d.rayleigh_time_s, tr, 1e-18);
  // A fraction above 0.4 warns through the registry range; above 1 fails.
  EXPECT_EQ(parse_deck(kBase + "time_step: {rayleigh_fraction: 0.5}\n", deck_name()).warnings.size(), 1u);
  EXPECT_HAS(error_of(kBase + "time_step: {rayleigh_fraction: 1.5}\n"), "must be in (0, 1]");
  EXPECT_HAS(error_of(kBase + "time_step: {dt: 1e-6, rayleigh_fraction: 0.2}\n"), "not both");
}

TEST(Deck, MeshFileMissingUnreadableOpenNonManifold) {
  EXPECT_HAS(error_of(with_mesh("nothere.stl")), "key 'meshes[0].file': mesh file 'nothere.stl' not found");
  write("garbage.stl", "this is not an STL file\n");
  EXPECT_HAS(error_of(with_mesh("garbage.stl")), "mesh file 'garbage.stl' could not be read");
  write("plate.obj", kPlate);
  EXPECT_HAS(error_of(with_mesh("plate.obj")),
             "mesh file 'plate.obj' is not a closed, outward 2-manifold: not closed: 4 boundary edges");
  const Deck ok = parse_deck(with_mesh("plate.obj", "    allow_open: true\n"), deck_name());
  ASSERT_EQ(ok.meshes.size(), 1u);
  EXPECT_NEAR(ok.meshes[0].vertices[2].x, 1.01, 1e-15);  // 10 mm + 1 m offset
  write("fin.obj", kFin);
  EXPECT_HAS(error_of(with_mesh("fin.obj", "    allow_open: true\n")), "mesh file 'fin.obj' is not manifold (1 non-manifold edges");
  // Units: the same cube in metres is 1000 times larger.
  write("cube.obj", kCube);
  const Deck m = parse_deck(with_mesh("cube.obj", "    unit: m\n"), deck_name());
  EXPECT_NEAR(m.meshes[0].vertices[1].x, 11.0, 1e-12);
}

TEST(Deck, ClumpsAreInsertedWithoutOverlap) {
  const std::string clump =
      "  - name: clod\n    material: soil\n    spheres:\n      - {offset: [0, 0, 0], radius: 0.004}\n"
      "      - {offset: [0.004, 0, 0], radius: 0.003}\n";
  const std::string ins =
      "  - template: clod\n    region: {type: box, min: [0, 0, 0.1], max: [0.1, 0.1, 0.19]}\n    count: 150\n";
  const std::string text = replaced(replaced(kBase, "insertions:\n", clump + "insertions:\n"), "walls:\n", ins + "walls:\n");
  const Deck d = parse_deck(text, deck_name());
  ASSERT_EQ(d.templates.size(), 2u);
  EXPECT_TRUE(d.templates[1].is_clump());
  EXPECT_DOUBLE_EQ(d.templates[1].bounding_radius(), 0.007);
  EXPECT_DOUBLE_EQ(d.templates[1].smallest_radius(), 0.003);
  // The Rayleigh time is that of the smallest sphere: the 3 mm clump member (< 0.95 x 4 mm).
  EXPECT_DOUBLE_EQ(d.rayleigh_time_s, rayleigh_time(0.003, 2600, 2 * 1.82e6 * 1.37, 0.37));
  const auto sim = build_simulation(d);
  const auto sim2 = build_simulation(d);
  ASSERT_EQ(sim->clumps().size(), 150u);
  const auto& p = sim->particles();
  ASSERT_EQ(p.size(), 200u + 2 * 150u);
  double min_gap = 1e9;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.x[i].x, sim2->particles().x[i].x);  // same seed, same clumps
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (p.body[i] < 0 || p.body[i] != p.body[j])
        min_gap = std::min(min_gap, norm(p.x[i] - p.x[j]) - p.radius[i] - p.radius[j]);
    // Members stay inside the region (+ bounding sphere), free spheres in theirs.
    if (p.body[i] >= 0) EXPECT_GE(p.x[i].z - p.radius[i], 0.1 - 1e-12);
  }
  EXPECT_GE(min_gap, 0.0);
  EXPECT_HAS(error_of(replaced(text, "radius: 0.003}\n", "radius: 0.003}\n    size: {distribution: uniform, min: 0.9, max: 1.1}\n")),
             "key 'templates[1].size': clump templates take no size distribution");
  EXPECT_HAS(error_of(replaced(kBase, "radius: 0.004\n", "radius: 0.004\n    spheres: [{radius: 0.001}]\n")),
             "give radius (a sphere) or spheres (a clump), not both");
}

TEST(Deck, ClumpMassTargetUsesTheUnionMass) {
  const std::string clump =
      "  - name: clod\n    material: soil\n    spheres:\n      - {offset: [0, 0, 0], radius: 0.004}\n"
      "      - {offset: [0.004, 0, 0], radius: 0.003}\n";
  std::string text = replaced(kBase, "insertions:\n", clump + "insertions:\n");
  text = replaced(replaced(text, "template: s8", "template: clod"), "count: 200", "mass: 0.1");
  const auto sim = build_simulation(parse_deck(text, deck_name()));
  const double m1 = sim->clump_template(0).mass;
  // Overlapping spheres: the union is lighter than the two spheres summed.
  EXPECT_LT(m1, 2600 * 4.0 / 3.0 * M_PI * (std::pow(0.004, 3) + std::pow(0.003, 3)));
  const double n = double(sim->clumps().size());
  EXPECT_GE(n * m1, 0.1);
  EXPECT_LT((n - 1) * m1, 0.1);
}

TEST(Deck, KeysOfAnotherVariantAreErrors) {
  EXPECT_HAS(error_of(replaced(kBase, "material: steel\n", "material: steel\n    normal: [0, 0, 1]\n")),
             "t.yaml:32: key 'walls[0].normal': does not apply to type 'box'");
  EXPECT_HAS(error_of(replaced(kBase, "max: [0.1, 0.1, 0.1]}", "max: [0.1, 0.1, 0.1], radius: 0.1}")),
             "key 'insertions[0].region.radius': does not apply to type 'box'");
}

TEST(Deck, MissingFileAndRequiredKeys) {
  EXPECT_THROW(load_deck((dir() / "none.yaml").string()), biotill::InputError);
  EXPECT_HAS(error_of(replaced(kBase, "duration: 0.01\n", "")), "key 'duration': missing (required)");
  EXPECT_HAS(error_of(replaced(kBase, "count: 200", "count: 200\n    mass: 1")),
             "give exactly one of count, bulk_density or mass");
  EXPECT_HAS(error_of("duration: [1\n"), "t.yaml:");
}
