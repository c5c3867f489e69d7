// Soil-bin preparation on tiny bins (a few hundred 16 mm particles): settling,
// trimming, the cache (miss, hit with identical particles, corrupt file),
// cache keys, bonds of a bonded layer, input errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "biotill/common/build_id.hpp"
#include "biotill/common/error.hpp"
#include "biotill/tillage/soil_bin.hpp"

using namespace biotill;
using namespace biotill::tillage;
namespace fs = std::filesystem;

namespace {
BinSpec tiny() {
  BinSpec s;
  s.preset = "yrd-loam";
  s.scale = Scale::quick;
  s.size = BinSize{0.15, 0.12, 0.08};
  s.seed = 7;
  return s;
}

fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("biotill_test_tillage_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

void expect_same(const SoilBed& a, const SoilBed& b) {
  ASSERT_EQ(a.particles.size(), b.particles.size());
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    EXPECT_EQ(std::memcmp(&a.particles[i].x, &b.particles[i].x, sizeof(dem::Vec3)), 0) << i;
    EXPECT_EQ(a.particles[i].radius, b.particles[i].radius) << i;
    EXPECT_EQ(a.particles[i].material, b.particles[i].material) << i;
  }
  EXPECT_EQ(a.bulk_density, b.bulk_density);
  EXPECT_EQ(a.contacts, b.contacts);
  EXPECT_EQ(a.dt, b.dt);
}

const SoilBed& tiny_bed() {
  static const SoilBed bed = prepare_bed(tiny());
  return bed;
}
}  // namespace

TEST(TillageBin, SettlesAndIsTrimmedToTheSurface) {
  const SoilBed& bed = tiny_bed();
  ASSERT_GT(bed.particles.size(), 200u);
  double top = 0, bottom = 1;
  for (const auto& q : bed.particles) {
    top = std::max(top, q.x.z + q.radius);
    bottom = std::min(bottom, q.x.z - q.radius);
    EXPECT_GE(q.x.x, 0.0);
    EXPECT_LE(q.x.x, 0.15);
    EXPECT_GE(q.x.y, 0.0);
    EXPECT_LE(q.x.y, 0.12);
  }
  EXPECT_LE(top, 0.08);          // trimmed: no particle top above the surface
  EXPECT_GT(top, 0.08 - 0.016);  // and the surface is reached within one diameter
  EXPECT_LT(bottom, 0.001);      // resting on the floor (soft contacts overlap it)
  // seed 003 criterion met at the end: KE < 0.01 J; resting bed: more contacts than particles
  EXPECT_LT(bed.kinetic_energy, 0.01);
  EXPECT_GE(bed.contacts, bed.particles.size());
  EXPECT_GE(bed.settle_time, tiny().settle.min_time);
  // Table 1 target 1563 kg/m^3: within 25 % in a bin only 7 diameters wide
  // (walls loosen the packing, soft hysteretic contacts compact it).
  EXPECT_NEAR(bed.bulk_density, 1563, 0.25 * 1563);
  EXPECT_FALSE(bed.from_cache);
}

TEST(TillageBin, CacheMissThenHitWithIdenticalParticles) {
  const fs::path dir = temp_dir("cache");
  const SoilBed a = prepare_bed(tiny(), dir);
  EXPECT_FALSE(a.from_cache);
  EXPECT_TRUE(fs::exists(dir / ("bed-" + a.key + ".bin")));
  expect_same(a, tiny_bed());  // the cache does not change the preparation
  const SoilBed b = prepare_bed(tiny(), dir);
  EXPECT_TRUE(b.from_cache);
  EXPECT_EQ(a.key, b.key);
  expect_same(a, b);
  // A corrupt file is a miss: prepared again (same particles) and rewritten.
  const fs::path f = dir / ("bed-" + a.key + ".bin");
  { std::ofstream(f, std::ios::binary | std::ios::trunc) << "BTBED001 not a bed"; }
  const SoilBed c = prepare_bed(tiny(), dir);
  EXPECT_FALSE(c.from_cache);
  expect_same(a, c);
  EXPECT_TRUE(prepare_bed(tiny(), dir).from_cache);
  // No temp files left behind by the atomic writes.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(e.path().extension(), ".bin");
  }
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

TEST(TillageBin, KeyCoversEverythingThatDefinesTheBed) {
  const std::string k = bed_key(tiny());
  EXPECT_EQ(k.size(), 16u);
  auto changed = [&](auto edit) {
    BinSpec s = tiny();
    edit(s);
    return bed_key(s) != k;
  };
  EXPECT_TRUE(changed([](BinSpec& s) { s.seed = 8; }));
  EXPECT_TRUE(changed([](BinSpec& s) { s.size->width = 0.13; }));
  EXPECT_TRUE(changed([](BinSpec& s) { s.scale = Scale::paper; }));
  EXPECT_TRUE(changed([](BinSpec& s) { s.preset = "xinjiang-sand"; }));
  EXPECT_TRUE(changed([](BinSpec& s) { s.radius_scale = 1.1; }));
  EXPECT_TRUE(changed([](BinSpec& s) { s.settle.mode = SettleCriteria::Mode::contacts; }));
  EXPECT_TRUE(changed([](BinSpec& s) { s.settle.max_speed = 0.04; }));
  EXPECT_TRUE(changed([](BinSpec& s) { s.overfill = 0.2; }));
  EXPECT_TRUE(changed([](BinSpec& s) { s.dt_fraction = 0.1; }));
  EXPECT_FALSE(changed([](BinSpec& s) { s.threads = 2; }));  // results do not depend on threads
  // The preset's values are part of the key text, not only its name.
  const std::string text = tillage::detail::bed_key_text(tiny());
  EXPECT_NE(text.find("41402"), std::string::npos);
  EXPECT_NE(text.find("2415"), std::string::npos);
}

TEST(TillageBin, TwoThreadsGiveTheSameBed) {
  BinSpec s = tiny();
  s.threads = 2;
  expect_same(prepare_bed(s), tiny_bed());
}

TEST(TillageBin, ContactPlateauCriterion) {
  BinSpec s = tiny();
  s.settle.mode = SettleCriteria::Mode::contacts;
  const SoilBed bed = prepare_bed(s);
  EXPECT_GE(bed.contacts, bed.particles.size());
  double top = 0;
  for (const auto& q : bed.particles) top = std::max(top, q.x.z + q.radius);
  EXPECT_LE(top, 0.08);
}

TEST(TillageBin, BondedLayerGetsBondsOnlyInsideIt) {
  BinSpec s;
  s.preset = "tobacco-clay";
  s.size = BinSize{0.1, 0.1, 0.3};
  const SoilBed bed = prepare_bed(s);
  std::size_t n[3] = {0, 0, 0};
  for (const auto& q : bed.particles) ++n[q.material];
  EXPECT_GT(n[0], 0u);
  EXPECT_GT(n[1], 0u);
  EXPECT_GT(n[2], 0u);
  auto sim = bed_simulation(bed);
  ASSERT_GT(sim->bonds().size(), n[2] / 2);  // a settled layer: more than one bond per two particles
  const auto& p = sim->particles();
  for (const auto& b : sim->bonds()) {
    EXPECT_EQ(p.type[sim->index_of(b.a)], 2);
    EXPECT_EQ(p.type[sim->index_of(b.b)], 2);
  }
}

TEST(TillageBin, BadSpecsAreInputErrors) {
  BinSpec s = tiny();
  s.overfill = -1;
  EXPECT_THROW(prepare_bed(s), InputError);
  s = tiny();
  s.size = BinSize{0.03, 0.12, 0.08};  // shorter than 4 diameters
  EXPECT_THROW(prepare_bed(s), InputError);
  s = tiny();
  s.preset = "peat";
  EXPECT_THROW(prepare_bed(s), InputError);
  s = tiny();
  s.settle.max_time = 0.05;  // below min_time
  EXPECT_THROW(prepare_bed(s), InputError);
}

TEST(TillageBin, NotSettlingInTimeIsANumericalError) {
  BinSpec s = tiny();
  s.settle.min_time = 0.0;
  s.settle.max_time = 0.04;  // still falling
  EXPECT_THROW(prepare_bed(s), NumericalError);
}

TEST(TillageBin, StonesAreMixedIntoTheirLayer) {
  BinSpec s;
  s.preset = "sandy-loam-stones";
  s.size = BinSize{0.12, 0.12, 0.08};
  const SoilBed bed = prepare_bed(s);
  std::size_t soil = 0, stones = 0;
  for (const auto& q : bed.particles) {
    (q.material == 1 ? stones : soil) += 1;
    if (q.material == 1) {
      EXPECT_GE(q.radius, 0.3 * 0.016 - 1e-12);  // quick: 16 mm nominal x [0.3, 0.9]
      EXPECT_LE(q.radius, 0.9 * 0.016 + 1e-12);
    }
  }
  EXPECT_GT(stones, 0u);
  EXPECT_GT(soil, 10 * stones);  // 5 % of the particles (some are trimmed)
}

TEST(TillageBin, FillByCount) {
  BinSpec s = tiny();
  s.count = 300;
  const SoilBed bed = prepare_bed(s);
  // 300 particles of 16 mm settle to ~60 mm in the 80 mm bin: none trimmed.
  EXPECT_EQ(bed.particles.size(), 300u);
  EXPECT_NE(bed_key(s), bed_key(tiny()));
  s.count = -1;
  EXPECT_THROW(prepare_bed(s), InputError);
}

TEST(TillageBin, SettleKeysParseAndRefuseBadValues) {
  SettleCriteria c;
  set_settle_key(c, "settle-mode", "time");
  set_settle_key(c, "settle-time", "0.75");
  set_settle_key(c, "settle-speed-percentile", "95");
  set_settle_key(c, "settle-max-rms-speed", "0.01");
  EXPECT_EQ(c.mode, SettleCriteria::Mode::time);
  EXPECT_DOUBLE_EQ(c.time, 0.75);
  EXPECT_DOUBLE_EQ(c.speed_percentile, 95);
  EXPECT_DOUBLE_EQ(c.max_rms_speed, 0.01);
  const auto lines = settle_deck_lines(c);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "settle-mode: time");
  auto message = [&](const std::string& k, const std::string& v) {
    try {
      set_settle_key(c, k, v);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("settle-mode", "calm"), "settle-mode = 'calm': must be kinetic, contacts or time");
  EXPECT_EQ(message("settle-max-time", "-1"), "settle-max-time = '-1' s: must be a number in (0, 10000]");
  EXPECT_EQ(message("settle-speed-percentile", "101"),
            "settle-speed-percentile = '101' %: must be a number in (0, 100]");
  EXPECT_EQ(message("settle-max-speed", "nan"), "settle-max-speed = 'nan' m/s: must be a number in (0, 100]");
  EXPECT_EQ(message("settle-time", "1s"), "settle-time = '1s' s: must be a number in (0, 10000]");
  EXPECT_EQ(message("settle-speed", "1"), "'settle-speed' is not a settle setting");
  // Every key is documented with its unit.
  for (const auto& k : settle_keys()) {
    EXPECT_FALSE(k.doc.empty()) << k.key;
    EXPECT_FALSE(k.unit.empty()) << k.key;
  }
}

TEST(TillageBin, PercentileCriterionSettlesAndReportsProgress) {
  // The test is on the 99th-percentile speed and the RMS speed, not on the
  // fastest particle, so it holds at the end of both stages.
  BinSpec s = tiny();
  s.seed = 11;
  std::vector<BedProgress> seen;
  s.progress = [&](const BedProgress& p) { seen.push_back(p); };
  const SoilBed bed = prepare_bed(s);
  ASSERT_GE(seen.size(), 3u);
  EXPECT_EQ(seen.front().stage, "settling");
  EXPECT_EQ(seen.back().stage, "settling after trimming");
  const BedProgress& last = seen.back();
  EXPECT_LT(last.speed_percentile, s.settle.max_speed);
  EXPECT_LT(last.rms_speed, s.settle.max_rms_speed);
  EXPECT_GT(last.particle_steps_per_s, 0.0);
  EXPECT_GE(last.eta_s, 0.0);
  EXPECT_GE(last.particles, bed.particles.size());  // the last trim may remove a few more
  EXPECT_FALSE(bed_progress_line(last).empty());
  // The progress callback is not part of the key.
  BinSpec quiet = s;
  quiet.progress = nullptr;
  EXPECT_EQ(bed_key(quiet), bed_key(s));
}

TEST(TillageBin, FixedTimeSettleRunsExactlyItsTime) {
  BinSpec s = tiny();
  s.settle.mode = SettleCriteria::Mode::time;
  s.settle.time = 0.4;
  const SoilBed bed = prepare_bed(s);
  // 0.4 s, then a fifth of it after trimming, to within one step each.
  EXPECT_NEAR(bed.settle_time, 0.48, 2 * bed.dt);
  double top = 0;
  for (const auto& q : bed.particles) top = std::max(top, q.x.z + q.radius);
  EXPECT_LE(top, 0.08 + 1e-12);
  EXPECT_GT(bed.particles.size(), 200u);
}

TEST(TillageBin, NotSettledMessageNamesTheCriteriaAndTheirKeys) {
  BinSpec s = tiny();
  s.settle.min_time = 0.0;
  s.settle.max_time = 0.04;
  try {
    prepare_bed(s);
    FAIL() << "settled in 0.04 s";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("not settled after 0.04"), std::string::npos) << m;
    EXPECT_NE(m.find("99th-percentile speed"), std::string::npos) << m;
    EXPECT_NE(m.find("raise settle-max-time"), std::string::npos) << m;
  }
}

// Every preset's quick bed at its default bin settles under the default
// criteria (1 thread; 6-15 k particles, 4-25 s each on the build machine).
class TillagePresetBed : public ::testing::TestWithParam<std::string> {};

TEST_P(TillagePresetBed, SettlesAtItsQuickDefaultBin) {
  BinSpec s;
  s.preset = GetParam();
  s.scale = Scale::quick;
  BedProgress last;
  s.progress = [&](const BedProgress& p) { last = p; };
  const SoilBed bed = prepare_bed(s);
  const SoilPreset p = soil_preset(s.preset, Scale::quick);
  EXPECT_GT(bed.particles.size(), 5000u);
  double top = 0;
  for (const auto& q : bed.particles) top = std::max(top, q.x.z + q.radius);
  EXPECT_LE(top, p.bin.depth + 1e-12);
  EXPECT_GT(top, p.bin.depth - 2 * p.nominal_radius);  // filled to the surface
  EXPECT_EQ(last.stage, "settling after trimming");
  EXPECT_LT(last.speed_percentile, s.settle.max_speed);
  EXPECT_LT(last.rms_speed, s.settle.max_rms_speed);
  // Bulk density near the target (the soft hysteretic soils compact ~15 %
  // beyond it; docs/tillage.md).
  const double target = p.bulk_density > 0 ? p.bulk_density : 0.55 * p.materials[p.layers[0].material].density;
  EXPECT_NEAR(bed.bulk_density, target, 0.25 * target);
  std::printf("%s: %zu particles, %.0f kg/m^3 (target %.0f), settled in %.2f s simulated\n", s.preset.c_str(),
              bed.particles.size(), bed.bulk_density, target, bed.settle_time);
}

INSTANTIATE_TEST_SUITE_P(AllPresets, TillagePresetBed, ::testing::ValuesIn(soil_preset_names()),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string n = i.param;
                           for (auto& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(TillageBin, CacheRefusesABedOfAnotherBuild) {
  const fs::path dir = temp_dir("build");
  BinSpec s = tiny();
  const SoilBed first = prepare_bed(s, dir);
  EXPECT_FALSE(first.from_cache);
  EXPECT_EQ(first.build, build_id());
  EXPECT_TRUE(prepare_bed(s, dir).from_cache);
  biotill::detail::override_build_id("biotill-other-build");
  const SoilBed again = prepare_bed(s, dir);  // another build: a miss, prepared again and rewritten
  EXPECT_FALSE(again.from_cache);
  EXPECT_EQ(again.build, "biotill-other-build");
  biotill::detail::override_build_id("");
  EXPECT_FALSE(prepare_bed(s, dir).from_cache);  // the file is the other build's now
  biotill::detail::override_build_id("biotill-third-build");
  s.reuse_other_builds = true;  // asked for: taken
  const SoilBed reused = prepare_bed(s, dir);
  EXPECT_TRUE(reused.from_cache);
  expect_same(reused, first);
  biotill::detail::override_build_id("");
  EXPECT_FALSE(build_id().empty());
  EXPECT_NE(build_id().find("+"), std::string::npos);
  fs::remove_all(dir);
}
