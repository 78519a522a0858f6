#pragma once
// DPD particles in structure-of-arrays form: one std::vector per component, so the pair loop
// streams through contiguous doubles.
#include <cstdint>
#include <vector>

#include "dpd/parameters.hpp"

namespace biofsi::dpd {

struct Particles {
  std::vector<double> x, y, z;       // positions
  std::vector<double> vx, vy, vz;    // velocities
  std::vector<double> fx, fy, fz;    // forces at the current positions
  std::vector<int> type;             // row/column of the InteractionTable
  std::vector<std::uint8_t> frozen;  // 1: interacts but is never moved (wall particles)
  // A stable name: the insertion index. The Simulation reorders particles for locality, so
  // code that holds on to a particle must hold its id (see index_by_id), not its index.
  std::vector<std::uint32_t> id;

  std::size_t size() const { return x.size(); }
  std::size_t mobile_count() const;
  // Appends a particle and returns its index (== its id while nothing was reordered).
  std::size_t add(const Vec3& r, const Vec3& v = Vec3::Zero(), int type = 0, bool frozen = false);
  void reserve(std::size_t n);

  Vec3 position(std::size_t i) const { return {x[i], y[i], z[i]}; }
  Vec3 velocity(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }
  Vec3 force(std::size_t i) const { return {fx[i], fy[i], fz[i]}; }
  void set_position(std::size_t i, const Vec3& r);
  void set_velocity(std::size_t i, const Vec3& v);

  // Reorders every array: new[k] = old[order[k]]; order must be a permutation.
  void permute(const std::vector<std::uint32_t>& order);
  // index_by_id()[id] = current index of the particle with that id.
  std::vector<std::uint32_t> index_by_id() const;
};

}  // namespace biofsi::dpd
