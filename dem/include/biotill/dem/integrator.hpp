#pragma once
// Velocity Verlet for spheres (LIGGGHTS fix nve/sphere): half kick, drift,
// forces at the new positions with half-step velocities, half kick.
#include <vector>

#include "biotill/dem/detail/block_claims.hpp"
#include "biotill/dem/particles.hpp"

namespace biotill::dem {

/// v += dt/2 f/m, w += dt/2 t/I, then x += dt v. Returns the largest
/// displacement (m) since the positions in 'x_ref' (same indexing). With
/// `claims`, blocks go to the threads as in the force pass (contiguous
/// per-thread ranges, detail/block_claims.hpp); the result is the same.
double kick_drift(Particles& p, const std::vector<Vec3>& x_ref, double dt, int threads,
                  detail::BlockClaims* claims = nullptr);

/// Particles whose displacement since x_ref exceeds a threshold, collected
/// by kick_drift on its way (the pass reads both positions anyway).
struct MovedWatch {
  double over = 0;                          ///< m, threshold (strictly more)
  std::vector<std::vector<int>>* blocks = nullptr;  ///< per block of kDriftBlock, ascending (null: none)
  /// Optional second reference (same indexing): its largest displacement
  /// goes to *max_cref (m).
  const std::vector<Vec3>* x_cref = nullptr;
  double* max_cref = nullptr;
  static constexpr int kDriftBlock = 2048;  ///< particles per block
};
/// As kick_drift with claims; also fills watch.blocks (ascending index over
/// the blocks in order, whatever the thread count) and *watch.max_cref, where given.
double kick_drift(Particles& p, const std::vector<Vec3>& x_ref, double dt, int threads,
                  detail::BlockClaims& claims, const MovedWatch& watch);
/// v += dt/2 f/m, w += dt/2 t/I.
void kick(Particles& p, double dt, int threads);

}  // namespace biotill::dem
