// Checkpoint/restart: 300 steps straight == 150 steps + save + load into a
// freshly built simulation + 150 steps, bit for bit, on 1 and 2 threads; and
// the typed errors for foreign, truncated, corrupt and mismatched files.
#include <gtest/gtest.h>

#include <sstream>

#include "bed.hpp"
#include "biotill/common/error.hpp"

using namespace dem_test;

namespace {
std::string saved_after(int threads, long steps) {
  auto sim = cohesive_bed(threads);
  sim->run(steps);
  std::ostringstream out;
  sim->save_state(out);
  return out.str();
}
std::string error_of(Simulation& sim, const std::string& bytes) {
  std::istringstream in(bytes);
  try {
    sim.load_state(in, "bed.ckpt");
  } catch (const biotill::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(DemState, SaveLoadContinuesBitwiseOn1And2Threads) {
  auto straight = cohesive_bed(1);
  straight->run(150);
  const long rebuilds = straight->num_rebuilds(), searches = straight->num_wall_searches();
  straight->run(150);
  // Rebuilds (and reorderings, every 2nd) and wall-candidate searches on both sides of the save.
  EXPECT_GE(rebuilds, 2);
  EXPECT_GT(straight->num_rebuilds(), rebuilds);
  EXPECT_GT(straight->num_wall_searches(), searches);
  for (int threads : {1, 2}) {
    const std::string bytes = saved_after(threads, 150);
    auto resumed = cohesive_bed(threads);
    std::istringstream in(bytes);
    resumed->load_state(in, "bed.ckpt");
    EXPECT_EQ(resumed->steps_done(), 150);
    EXPECT_GT(resumed->num_contacts(), 50u);  // histories were live at the save
    {  // the contact count of the last pass is saved (version 6), not estimated from the histories
      auto at_save = cohesive_bed(threads);
      at_save->run(150);
      EXPECT_EQ(resumed->num_contacts(), at_save->num_contacts());
    }
    EXPECT_NE(resumed->mesh(0).rotation_angle(), 0.0);
    EXPECT_LT(resumed->mesh(0).force().z, 0.0);  // mesh contacts (wall slots) were live too
    EXPECT_LT(resumed->plane_force(0).x, 0.0);   // and plane contacts
    resumed->run(150);
    EXPECT_EQ(state_difference(*straight, *resumed), "") << threads << " threads";
  }
  // The load really mattered: a fresh build run 150 steps is elsewhere.
  auto fresh = cohesive_bed(1);
  fresh->run(150);
  EXPECT_NE(state_difference(*straight, *fresh), "");
}

TEST(DemState, SaveAtStepZeroBeforeAnyForces) {
  // forces_valid_ = false and no neighbour list yet: the loaded copy must
  // build them itself, as the original does.
  auto a = cohesive_bed(1);
  std::ostringstream out;
  a->save_state(out);
  auto b = cohesive_bed(1);
  b->run(20);  // load replaces whatever b did
  std::istringstream in(out.str());
  b->load_state(in, "zero.ckpt");
  a->run(60);
  b->run(60);
  EXPECT_EQ(state_difference(*a, *b), "");
}

TEST(DemState, ForeignTruncatedCorruptAndMismatchedFilesAreInputErrors) {
  const std::string good = saved_after(1, 40);
  auto sim = cohesive_bed(1);
  sim->run(7);
  EXPECT_NE(error_of(*sim, "solid ascii stl, not a checkpoint at all").find("bed.ckpt: not a biotill DEM checkpoint"),
            std::string::npos);
  EXPECT_NE(error_of(*sim, good.substr(0, good.size() / 2)).find("bed.ckpt: checkpoint is truncated"),
            std::string::npos);
  EXPECT_NE(error_of(*sim, good.substr(0, 20)).find("header is truncated"), std::string::npos);
  std::string flipped = good;
  flipped[flipped.size() - 100] ^= 0x10;
  EXPECT_NE(error_of(*sim, flipped).find("checksum mismatch"), std::string::npos);
  std::string swapped = good;
  std::swap(swapped[12], swapped[15]);  // byte-order mark 0x01020304 read reversed
  EXPECT_NE(error_of(*sim, swapped).find("another byte order"), std::string::npos);

  // Same engine, other deck: no mesh.
  ContactModelSpec s;
  SimulationConfig c;
  c.dt = 4e-6;
  c.reorder_every = 2;
  Simulation no_mesh(table(s), c);
  no_mesh.add_box({0, 0, 0}, {0.03, 0.03, 0.1}, 0);
  EXPECT_NE(error_of(no_mesh, good).find("does not match this simulation: different number of meshes"),
            std::string::npos);
  // A failed load leaves the simulation as it was.
  EXPECT_EQ(sim->steps_done(), 7);
  EXPECT_EQ(no_mesh.steps_done(), 0);
}

namespace {
// The cohesive bed plus clumps, parallel bonds and wear tracking on the mesh.
std::unique_ptr<Simulation> mixed_bed(int threads) {
  auto sim = cohesive_bed(threads, 4);
  sim->mesh(0).track_loads(1e-9);
  const int t = sim->add_clump_template({"pair", {{{-1.5e-3, 0, 0}, 2e-3}, {{1.5e-3, 0, 0}, 1.8e-3}}, 0});
  for (int k = 0; k < 6; ++k)
    sim->add_clump(t, {0.006 + 0.007 * (k % 3), 0.01 + 0.008 * (k / 3), 0.03}, rotation_quat({0.2 * k, 0.1, 0}),
                   {0, 0, -0.5});
  BondParams b;
  b.normal_stiffness = 1e9;
  b.shear_stiffness = 7e8;
  b.critical_normal_stress = 5e3;
  b.critical_shear_stress = 5e3;
  sim->add_bond_type(b);
  sim->bond_touching(0, 3e-4);
  return sim;
}
}  // namespace

TEST(DemState, ClumpsBondsAndWearContinueBitwise) {
  for (int threads : {1, 2}) {
    auto straight = mixed_bed(threads);
    ASSERT_GT(straight->bonds().size(), 10u);
    straight->run(400);
    auto first = mixed_bed(threads);
    first->run(200);
    std::stringstream buf;
    first->save_state(buf);
    auto resumed = mixed_bed(threads);
    resumed->load_state(buf, "mixed.ckpt");
    resumed->run(200);
    EXPECT_EQ(state_difference(*straight, *resumed), "") << threads << " threads";
    EXPECT_TRUE(bitwise_equal(straight->clumps().q, resumed->clumps().q));
    EXPECT_TRUE(bitwise_equal(straight->clumps().L, resumed->clumps().L));
    EXPECT_EQ(straight->num_broken_bonds(), resumed->num_broken_bonds());
    double wa = 0, wb = 0;
    for (int k = 0; k < int(straight->mesh(0).num_triangles()); ++k) {
      wa += straight->mesh(0).loads().wear_volume(k);
      wb += resumed->mesh(0).loads().wear_volume(k);
    }
    EXPECT_GT(wa, 0.0);
    EXPECT_EQ(wa, wb);
  }
}
