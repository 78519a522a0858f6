// Vertex positions and forces follow the particles by id when the DPD system reorders them.
#include <gtest/gtest.h>

#include <numeric>

#include "ctc/dpd_coupling.hpp"
#include "membrane/icosphere.hpp"

using namespace biofsi::membrane;
using namespace biofsi::ctc;

TEST(DpdCoupling, GatherAndScatterByIdAfterReordering) {
  biofsi::dpd::Particles particles;
  particles.add(biofsi::dpd::Vec3(9, 9, 9));  // a fluid particle before the membrane
  const TriangleMesh mesh = icosphere(1, 2.0, Eigen::Vector3d(5, 5, 5));
  const auto ids = add_vertex_particles(particles, mesh.vertices(), 2);
  ASSERT_EQ(ids.size(), static_cast<std::size_t>(mesh.vertex_count()));
  std::vector<std::uint32_t> reversed(particles.size());
  std::iota(reversed.rbegin(), reversed.rend(), 0u);
  particles.permute(reversed);
  EXPECT_EQ((gather_positions(particles, ids) - mesh.vertices()).norm(), 0.0);
  const Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Random(3, mesh.vertex_count());
  add_forces_to_particles(particles, ids, f);
  add_forces_to_particles(particles, ids, f);
  const auto index = particles.index_by_id();
  for (std::size_t k = 0; k < ids.size(); ++k)
    EXPECT_EQ(particles.force(index[ids[k]]), Eigen::Vector3d(2.0 * f.col(static_cast<Eigen::Index>(k))));
  EXPECT_EQ(particles.force(index[0]), Eigen::Vector3d::Zero());
  EXPECT_EQ(particles.type[index[ids[0]]], 2);
}

TEST(DpdCoupling, UnwrapsAcrossAPeriodicFace) {
  biofsi::dpd::Particles particles;
  const biofsi::dpd::Box box(Eigen::Vector3d(10, 10, 10));
  const TriangleMesh mesh = icosphere(1, 2.0, Eigen::Vector3d(0.5, 5, 5));  // crosses x = 0
  const auto ids = add_vertex_particles(particles, mesh.vertices(), 1);
  for (std::size_t i = 0; i < particles.size(); ++i) particles.set_position(i, box.wrap(particles.position(i)));
  const Eigen::Matrix3Xd x = positions_unwrapped(particles, ids, box);
  const Eigen::Vector3d shift = x.col(0) - mesh.vertices().col(0);
  EXPECT_LT(((x.colwise() - shift) - mesh.vertices()).norm(), 1e-12);
}
