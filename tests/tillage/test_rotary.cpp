// Rotary tillage test: kinematics and input checks (plan_rotary, no run), and
// runs of the IT245 blade in a small quick-scale yrd-loam bin: non-zero
// torque with the documented sign, and the acceptance (more torque at
// 140 mm than at 60 mm depth; at 320 rpm than at 160 rpm).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "empty_bed.hpp"
#include "biotill/blades/roller.hpp"
#include "biotill/common/error.hpp"
#include "biotill/geometry/mesh_io.hpp"
#include "biotill/tillage/rotary.hpp"
#include "biotill/tillage/rotary_report.hpp"

#include <nlohmann/json.hpp>

using namespace biotill;
using namespace biotill::tillage;

namespace {
const geometry::TriMesh& it245() {
  static const geometry::TriMesh m = blade_mesh("it245", dem_blade_settings());
  return m;
}

using biotill::tillage::test::empty_bed;

RotarySpec spec(double depth, double rpm) {
  RotarySpec s;
  s.blade_mm = it245();
  s.blade_name = "it245";
  s.depth = depth;
  s.rpm = rpm;
  s.speed = 0.5;
  return s;
}

template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The run bed: 0.5 x 0.15 m, 160 mm deep, 16 mm particles (~3600).
const SoilBed& run_bed() {
  static const SoilBed bed = [] {
    BinSpec s;
    s.preset = "yrd-loam";
    s.scale = Scale::quick;
    s.size = BinSize{0.5, 0.15, 0.16};
    return prepare_bed(s);
  }();
  return bed;
}
}  // namespace

TEST(TillageRotary, KinematicsOfThePlan) {
  const SoilBed bed = empty_bed(5.0, 0.3, 0.2);
  const RotaryResult r = plan_rotary(bed, spec(0.1, 240));
  const double w = 240 * 2 * M_PI / 60;
  EXPECT_NEAR(r.omega, w, 1e-12);
  EXPECT_NEAR(r.radius, 0.245, 1e-9);                 // IT245 rotation radius
  EXPECT_NEAR(r.shaft_height, 0.2 + 0.245 - 0.1, 1e-9);
  EXPECT_NEAR(r.speed_ratio, 0.245 * w / 0.5, 1e-9);  // lambda = R w / v = 12.3
  EXPECT_NEAR(r.bite_length, 0.5 * 60 / 240, 1e-12);  // v per revolution = 0.125 m
  // The first deepest tip point (t = pi / (2 w)) lies 10 mm inside the front wall.
  EXPECT_NEAR(r.start_x + 0.5 * M_PI / (2 * w), 0.01, 1e-12);
  // The blade touches the soil no later than its tip reaches the surface
  // (theta = asin((R - h) / R)), and not before it has turned down to it.
  const double tip_in = std::asin(0.145 / 0.245) / w;
  EXPECT_LE(r.t_entry, tip_in + 1e-3);
  EXPECT_GT(r.t_entry, 0.5 * tip_in);
  // Window: from the tip leaving the soil after the first (wedge) bite,
  // theta = pi - asin((R - h) / R), for one revolution.
  const double T = 0.25, dts = T / 3600;
  EXPECT_NEAR(r.t_steady, (M_PI - std::asin(0.145 / 0.245)) / w, 2 * dts);
  EXPECT_NEAR(r.t_end, r.t_steady + T, 1e-12);
  // Cut stretch of the window: the tip below the surface inside the bin.
  EXPECT_GT(r.cut_x_hi - r.cut_x_lo, 0.5 * T);
  EXPECT_TRUE(r.warnings.empty());
  // dt capped so the tip moves <= 0.1 r_min per step
  EXPECT_NEAR(r.dt, std::min(1e-4, 0.1 * 0.0076 / (0.245 * w + 0.5)), 1e-15);
  const RotaryResult rev = [&] {
    RotarySpec s = spec(0.1, 240);
    s.rotation = Rotation::reverse;
    return plan_rotary(bed, s);
  }();
  EXPECT_NEAR(rev.omega, -w, 1e-12);
  // Reverse (up-cut): the tip comes round the bottom and enters later.
  EXPECT_GT(rev.t_entry, r.t_entry);
}

TEST(TillageRotary, SpeedRatioAtMostOneIsAWarning) {
  const SoilBed bed = empty_bed(60.0, 0.3, 0.2);
  RotarySpec s = spec(0.1, 10);  // lambda = 0.245 * 1.047 / 0.5 = 0.51
  const RotaryResult r = plan_rotary(bed, s);
  EXPECT_NEAR(r.speed_ratio, 0.5131, 1e-3);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("lambda"), std::string::npos);
}

TEST(TillageRotary, BadInputsSayWhatIsWrong) {
  const SoilBed bed = empty_bed(0.6, 0.15, 0.16);
  EXPECT_NE(error_of([&] { plan_rotary(bed, spec(0.2, 240)); }).find("beyond the bin"), std::string::npos);
  EXPECT_NE(error_of([&] { plan_rotary(bed, spec(0.0, 240)); }).find("depth"), std::string::npos);
  EXPECT_NE(error_of([&] { plan_rotary(bed, spec(0.1, -5)); }).find("rpm"), std::string::npos);
  // 160 rpm: bite 0.1875 m, the window needs ~0.45 m of bin
  const SoilBed short_bed = empty_bed(0.3, 0.15, 0.16);
  EXPECT_NE(error_of([&] { plan_rotary(short_bed, spec(0.1, 160)); }).find("too short"), std::string::npos);
  const SoilBed narrow = empty_bed(0.6, 0.08, 0.16);
  EXPECT_NE(error_of([&] { plan_rotary(narrow, spec(0.1, 240)); }).find("wide"), std::string::npos);
  // A blade of 50 mm radius cannot reach 100 mm with its shaft above the soil.
  RotarySpec s = spec(0.1, 240);
  s.blade_mm.vertices = {{0, 0, -50}, {10, 0, -40}, {0, 10, -40}, {0, 0, -40}};
  s.blade_mm.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  EXPECT_NE(error_of([&] { plan_rotary(bed, s); }).find("does not reach the soil"), std::string::npos);
  EXPECT_NE(error_of([] { blade_mesh("no-such-blade"); }).find("it245"), std::string::npos);
  EXPECT_THROW(rotation_from_name("sideways"), InputError);
}

// Acceptance of the issue: IT245, yrd-loam quick, 0.5 m/s, one steady
// revolution each. Three runs shared by the tests below.
namespace {
struct Runs {
  RotaryResult shallow = run_rotary(run_bed(), spec(0.06, 160));
  RotaryResult deep = run_rotary(run_bed(), spec(0.14, 160));
  RotaryResult deep_fast = run_rotary(run_bed(), spec(0.14, 320));
};
const Runs& runs() {
  static const Runs r;
  return r;
}

double mean_torque_y(const RotaryResult& r) {
  double ty = 0;
  int n = 0;
  for (const auto& q : r.series)
    if (q.t >= r.t_steady) ty += q.torque_y, ++n;
  return ty / n;
}
}  // namespace

// One TEST: ctest runs every TEST in its own process, and the three runs
// (about 40 s on one core) must not be repeated per assertion group.
TEST(TillageRotary, It245InQuickYrdLoam) {
  const Runs& R = runs();
  const RotaryResult& r = R.shallow;
  std::printf("IT245 yrd-loam quick, %zu particles, 0.5 m/s: 60 mm 160 rpm %.3f N m, 140 mm 160 rpm %.3f N m, "
              "140 mm 320 rpm %.3f N m\n",
              r.particles, r.mean_drive_torque, R.deep.mean_drive_torque, R.deep_fast.mean_drive_torque);
  // Sign convention: the soil resists forward rotation (w > 0 about +y): its
  // torque on the blade about +y is negative, the drive torque positive, equal.
  EXPECT_GT(r.mean_drive_torque, 0.1);
  EXPECT_LT(mean_torque_y(r), -0.1);
  EXPECT_NEAR(r.mean_drive_torque, -mean_torque_y(r), 1e-9 * std::abs(r.mean_drive_torque));
  EXPECT_NEAR(r.mean_power, r.mean_drive_torque * r.omega, 1e-9 * r.mean_power);
  EXPECT_GT(r.series.size(), 100u);
  // No contact before the blade enters the soil.
  for (const auto& q : r.series)
    if (q.t < r.t_entry) EXPECT_EQ(q.drive_torque, 0.0) << q.t;
  // Forward (down-cut) rotation: the soil pushes the blade forward and up.
  EXPECT_GT(R.deep.mean_fx, 0);
  EXPECT_GT(R.deep.mean_fz, 0);
  // The acceptance (seed 000 Table 9 trends).
  EXPECT_GT(R.deep.mean_drive_torque, r.mean_drive_torque) << "140 mm vs 60 mm at 160 rpm";
  EXPECT_GT(R.deep_fast.mean_drive_torque, R.deep.mean_drive_torque) << "320 rpm vs 160 rpm at 140 mm";
  // Metrics of the 140 mm run (rotary_report.hpp).
  const RotaryReport rep = report_rotary(R.deep, spec(0.14, 160), run_bed());
  const double rnom = run_bed().preset.nominal_radius;
  std::printf("140 mm: disturbed longitudinal %.4f m^2 (max depth %.3f m), cross-section %.4f m^2, OMI %.3f, "
              "zone speed %.3f m/s, thrown %zu, wear %.3g m^3\n",
              rep.longitudinal.area_m2, *std::max_element(rep.longitudinal.depth_m.begin(), rep.longitudinal.depth_m.end()),
              rep.cross_section.area_m2, rep.mixing ? rep.mixing->omi : -1.0, rep.intensity.mean_speed_m_s,
              rep.thrown.crossed_count, rep.wear.total_m3);
  // The disturbed boundary reaches the tillage depth, not the floor (the
  // deepest centre lies within a particle diameter of 140 mm).
  const double dmax = *std::max_element(rep.longitudinal.depth_m.begin(), rep.longitudinal.depth_m.end());
  EXPECT_GT(dmax, 0.14 - 2 * rnom);
  EXPECT_LT(dmax, 0.14 + 2 * rnom);
  // Cross-section: at least the blade's width x half the depth, at most the bin's width x depth.
  EXPECT_GT(rep.cross_section.area_m2, 0.5 * rep.tilled_width_m * 0.14);
  EXPECT_LT(rep.cross_section.area_m2, run_bed().size.width * 0.14);
  EXPECT_GT(rep.longitudinal.area_m2, 0.5 * (R.deep.cut_x_hi - R.deep.cut_x_lo) * 0.14);
  ASSERT_TRUE(rep.mixing.has_value());
  EXPECT_GT(rep.mixing->omi, 0.05);  // an untouched bed has OMI 0 (test_mixing)
  EXPECT_LE(rep.mixing->omi, 1.0);
  EXPECT_GT(rep.intensity.mean_speed_m_s, 0.0);
  EXPECT_GT(rep.wear.total_m3, 0.0);
  double fsum = 0;
  for (double f : rep.wear.fraction) fsum += f;
  EXPECT_NEAR(fsum, 1.0, 1e-12);
  EXPECT_NEAR(rep.torque.mean_Nm, R.deep.mean_drive_torque, 1e-9 * R.deep.mean_drive_torque);
  // Seed 002 Fig. 10 shape: F1 peaks between the entry and just past the
  // deepest point (53 deg there); F2 is upward (negative) first, before the
  // deepest point and no later than the F1 peak, then downward.
  const ResistanceShape& sh = rep.shape;
  std::printf("140 mm 160 rpm: F1 peak %.1f N at %.1f deg (entry %.1f), F2 min %.1f N at %.1f deg, max %.1f N at "
              "%.1f deg\n",
              sh.f1_peak_N, sh.f1_peak_deg, sh.entry_deg, sh.f2_min_N, sh.f2_min_deg, sh.f2_max_N, sh.f2_max_deg);
  EXPECT_NEAR(sh.entry_deg, std::asin((0.245 - 0.14) / 0.245) * 180 / M_PI, 1e-9);
  EXPECT_GT(sh.f1_peak_N, 0);
  EXPECT_GE(sh.f1_peak_deg, sh.entry_deg - 5);
  EXPECT_LE(sh.f1_peak_deg, 100);
  EXPECT_LT(sh.f2_min_N, -0.2 * sh.f1_peak_N);
  EXPECT_LT(sh.f2_min_deg, 90);
  EXPECT_LE(sh.f2_min_deg, sh.f1_peak_deg + 10);
  EXPECT_GT(sh.f2_max_N, 0);
  EXPECT_GT(sh.f2_max_deg, sh.f2_min_deg);
  EXPECT_NEAR(rep.power_W, R.deep.mean_drive_torque * 160 * 2 * M_PI / 60, 1e-6 * rep.power_W);
  // Output files
  const auto dir = std::filesystem::temp_directory_path() / ("biotill_test_rotary_" + std::to_string(::getpid()));
  const auto plots = write_rotary(dir, r, spec(0.06, 160), run_bed());
  std::ifstream csv(dir / "timeseries.csv");
  std::string line, header;
  while (std::getline(csv, line))
    if (!line.empty() && line[0] != '#') {
      header = line;
      break;
    }
  EXPECT_EQ(header,
            "t_s,angle_rad,shaft_x_m,Fx_N,Fy_N,Fz_N,Ty_Nm,drive_torque_Nm,torque_per_blade_Nm,F1_horizontal_N,"
            "F2_vertical_N,F3_lateral_N");
  ASSERT_EQ(plots.size(), 3u);
  for (const auto& p : plots) EXPECT_GT(std::filesystem::file_size(p), 10000u) << p;
  std::ifstream js(dir / "summary.json");
  const auto j = nlohmann::json::parse(js);
  EXPECT_EQ(j["metrics"]["drive_torque_mean"]["unit"], "N.m");
  EXPECT_NEAR(j["metrics"]["drive_torque_mean"]["value"].get<double>(), r.mean_drive_torque, 1e-9);
  EXPECT_EQ(j["metrics"]["disturbed_longitudinal_area"]["unit"], "m^2");
  EXPECT_TRUE(j["metrics"].contains("mixing_omi"));
  EXPECT_TRUE(j["metrics"].contains("wear_bending_zone_volume"));
  EXPECT_EQ(j["setup"]["soil"]["preset"], "yrd-loam");
  for (const char* f : {"torque_vs_angle.csv", "disturbed_profiles.csv", "blade_wear.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  std::filesystem::remove_all(dir);
}

TEST(TillageRotary, BladeFromAMeshFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("biotill_test_blade_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  geometry::write_mesh(dir / "it245.obj", it245());  // OBJ: exact round trip
  const geometry::TriMesh m = blade_mesh((dir / "it245.obj").string());
  EXPECT_EQ(m.triangles.size(), it245().triangles.size());
  EXPECT_NEAR(geometry::max_radius_about_y(m), 245.0, 1e-9);
  EXPECT_THROW(blade_mesh((dir / "it245.obj").string(), {"bevel=off"}), InputError);
  EXPECT_THROW(blade_mesh("it245", {"no_such_key=1"}), InputError);
  std::filesystem::remove_all(dir);
}

// A roller of two blades (1 per flange, 100 mm apart, 180 deg apart) in the
// same bed as one blade: the report divides the shaft torque by the blade
// count, and two blades cutting their own furrows need about twice the torque.
TEST(TillageRotary, RollerOfTwoBladesAgainstOneBlade) {
  BinSpec bs;
  bs.preset = "yrd-loam";
  bs.scale = Scale::quick;
  bs.size = BinSize{0.4, 0.3, 0.12};
  const SoilBed bed = prepare_bed(bs);
  RotarySpec one = spec(0.06, 240);
  RotarySpec two = one;
  two.blade_mm = blades::build_roller_mesh("it245", dem_blade_settings(),
                                           blades::RollerSpec{2, 1, 100, 180, blades::HandPattern::Split});
  two.blade_count = 2;
  const RotaryResult r1 = run_rotary(bed, one), r2 = run_rotary(bed, two);
  const RotaryReport rep2 = report_rotary(r2, two, bed);
  std::printf("one blade %.3f N m, two-blade roller %.3f N m (%.3f per blade)\n", r1.mean_drive_torque,
              r2.mean_drive_torque, rep2.torque_per_blade.mean_Nm);
  EXPECT_NEAR(rep2.torque_per_blade.mean_Nm, r2.mean_drive_torque / 2, 1e-12 * r2.mean_drive_torque);
  EXPECT_GT(r2.mean_drive_torque, 1.3 * r1.mean_drive_torque);
  EXPECT_LT(r2.mean_drive_torque, 2.7 * r1.mean_drive_torque);
}

// One contact per smooth mesh patch: the IT245's spiral side cutting edge
// sampled 4x finer (320 instead of 80 segments, 0.28 instead of 1.1 mm, both
// far below the 16 mm particles) leaves the mean drive torque in the same
// bed within 1 %.
TEST(TillageRotary, It245TorqueDoesNotDependOnTheEdgeSampling) {
  RotarySpec coarse = spec(0.1, 240);
  coarse.steady_revolutions = 2;
  RotarySpec fine = coarse;
  std::vector<std::string> set = dem_blade_settings();
  set.push_back("edge_segments=320");
  fine.blade_mm = blade_mesh("it245", set);
  ASSERT_GT(fine.blade_mm.triangles.size(), coarse.blade_mm.triangles.size() + 400);
  const RotaryResult a = run_rotary(run_bed(), coarse), b = run_rotary(run_bed(), fine);
  std::printf("IT245 spiral edge 80 segments %.4f N m, 320 segments %.4f N m (%+.2f %%)\n", a.mean_drive_torque,
              b.mean_drive_torque, 100 * (b.mean_drive_torque / a.mean_drive_torque - 1));
  EXPECT_NEAR(b.mean_drive_torque, a.mean_drive_torque, 0.01 * a.mean_drive_torque);
}
