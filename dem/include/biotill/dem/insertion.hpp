#pragma once
// Filling a region with non-overlapping spheres (EDEM static factory /
// LIGGGHTS fix insert/pack): sizes from a SizeDistribution, positions random
// (seeded, overlap test on a uniform grid) or on a cubic lattice. SI units.
// Used by decks and, later, soil-bin filling.
#include <cstdint>
#include <string>
#include <vector>

#include "biotill/dem/size_distribution.hpp"
#include "biotill/dem/vec3.hpp"

namespace biotill::dem {

struct Region {
  enum class Kind { box, cylinder };
  Kind kind = Kind::box;
  Vec3 lo, hi;           ///< box corners, m
  Vec3 base;             ///< cylinder: centre of the base disc, m
  Vec3 axis{0, 0, 1};    ///< cylinder: axis direction (normalised by validate)
  double radius = 0;     ///< cylinder radius, m
  double length = 0;     ///< cylinder length along axis, m

  static Region box(Vec3 lo, Vec3 hi) { Region r; r.lo = lo; r.hi = hi; return r; }
  static Region cylinder(Vec3 base, Vec3 axis, double radius, double length);
  double volume() const;  ///< m^3
  /// True when the whole sphere (centre x, radius r) lies inside.
  bool contains(Vec3 x, double r) const;
  /// Axis-aligned bounds, m.
  void bounds(Vec3& lo, Vec3& hi) const;
};

/// Throws InputError naming 'what' for an empty or non-finite region; returns
/// the region with a unit cylinder axis.
Region validated(Region r, const std::string& what);

struct InsertedSphere {
  Vec3 x;         ///< centre, m
  double radius;  ///< m
};

struct InsertionSpec {
  Region region;
  SizeDistribution size;
  double nominal_radius = 0;  ///< m; radius = factor * nominal_radius
  /// How many: count > 0, or else target_mass > 0 (kg, reached when the
  /// inserted solid mass first reaches it, with `density`).
  long count = 0;
  double target_mass = 0;     ///< kg
  double density = 0;         ///< kg/m^3 of the particle solid (for target_mass)
  /// kg of one particle at factor 1 when it is not a solid sphere of
  /// nominal_radius (a clump inserted as its bounding sphere); 0 = solid sphere.
  double nominal_mass = 0;
  enum class Placement { random, lattice };
  Placement placement = Placement::random;
  long attempts_per_particle = 1000;  ///< random: tries before giving up
  std::uint64_t seed = 1;
  std::string what = "insertion";     ///< names the insertion in messages
};

/// Number of particles whose sampled sizes first reach target_mass (or
/// `count`), and their radii, in insertion order (deterministic for a seed).
std::vector<double> sample_radii(const InsertionSpec& s);

/// Inserts the spheres, none overlapping each other or `existing`, all inside
/// the region. Throws InputError naming s.what, the number placed and the
/// solid fraction asked for when the region cannot hold them. Identical
/// output for identical input and seed.
std::vector<InsertedSphere> insert_spheres(const InsertionSpec& s,
                                           const std::vector<InsertedSphere>& existing = {});

}  // namespace biotill::dem
