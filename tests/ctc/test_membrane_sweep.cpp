// The membrane's sweep over a step keeps fluid particles on their side: fast particles aimed
// through a moving membrane's face, edge and vertex bounce back at the analytic place and
// velocity and end outside, where the per-step side check of the closest membrane point
// (the check this replaces) lets them in; random fast paths against a moving, deforming
// membrane never end on the wrong side, and the old check would have leaked some of them.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "ctc/membrane_surface.hpp"
#include "ctc/membrane_sweep.hpp"
#include "membrane/icosphere.hpp"

using namespace biofsi::ctc;
using Vec3 = Eigen::Vector3d;

namespace {

constexpr double dt = 1e-3;
constexpr double R = 2.5;

// The per-step check this replaces (CtcSystem::bounce_off_membrane before continuous
// collision): a particle near the membrane at the end of the step whose closest membrane
// point puts it on the wrong side is mirrored through the tangent plane there.
Vec3 old_check(const MembraneSurface& end_surface, const Vec3& x, int side) {
  SurfacePoint s;
  if (!end_surface.near_surface(x) || !end_surface.nearest(x, s)) return x;
  if ((side > 0) == (s.distance >= 0)) return x;
  return x - 2.0 * s.distance * s.normal;
}

MembraneSurface surface_at(const biofsi::membrane::TriangleMesh& mesh, const Eigen::Matrix3Xd& x) {
  MembraneSurface s(mesh, 1.0);
  s.update(x, Eigen::Matrix3Xd::Zero(3, x.cols()));
  return s;
}

}  // namespace

// A sphere rising at V = 30 (0.03 per step, the chapter-6 impact speeds) and a particle
// falling 1.5 through it in one step (deeper than the old check's reach): it meets the
// plane of the top triangle at 0.2 - 1.5 tau = (V . n) dt tau and bounces back, v -> 2V - v.
TEST(MembraneSweep, FastParticleThroughAMovingFaceEdgeAndVertexBouncesBack) {
  const auto mesh = biofsi::membrane::icosphere(3, R);
  const Vec3 V(0.0, 0.0, 30.0);
  const Eigen::Matrix3Xd start = mesh.vertices(), end = start.colwise() + V * dt;
  MembraneSweep sweep(mesh);
  sweep.update(start, end, dt);
  const MembraneSurface after = surface_at(mesh, end);
  int top = 0;  // the triangle whose centroid is highest
  const auto centroid = [&](int t) {
    Vec3 c = Vec3::Zero();
    for (int k : mesh.triangles()[t]) c += start.col(k) / 3.0;
    return c;
  };
  for (int t = 0; t < static_cast<int>(mesh.triangles().size()); ++t)
    if (centroid(t).z() > centroid(top).z()) top = t;
  const auto& tri = mesh.triangles()[top];
  const Vec3 a = start.col(tri[0]), b = start.col(tri[1]);
  const Vec3 n = (b - a).cross(start.col(tri[2]) - a).normalized();
  int old_leaks = 0;
  for (const Vec3& aim : {centroid(top), Vec3(0.5 * (a + b)), a}) {
    const Vec3 p0 = aim + 0.2 * n, p1 = aim - 1.3 * n;
    ASSERT_FALSE(surface_at(mesh, start).inside(p0));
    ASSERT_TRUE(after.inside(p1));  // the unchecked path ends in the cell
    const MembraneSweep::Path path = sweep.resolve(p0, p1, 1);
    ASSERT_EQ(path.contacts, 1);
    EXPECT_FALSE(path.pinned);
    EXPECT_FALSE(after.inside(path.position));
    EXPECT_EQ(path.factor, -1.0);
    EXPECT_NEAR((path.shift - 2.0 * V).norm(), 0.0, 1e-9);  // u = V: a translation
    // The plane through the aim point (on the top face, or its edge or vertex) moves at V . n.
    const double tau = 0.2 / (1.5 + V.dot(n) * dt);
    const Vec3 hit = p0 + tau * (p1 - p0), s = (p1 - p0) / dt;
    EXPECT_NEAR((path.position - (hit + (1 - tau) * dt * (2.0 * V - s))).norm(), 0.0, 1e-8);
    if (after.inside(old_check(after, p1, 1))) ++old_leaks;
  }
  EXPECT_EQ(old_leaks, 3);  // the old check misses all three: the end is beyond its reach
}

// Random paths of up to 1.2 (fast) from both sides of a sphere that moves by 0.03 and whose
// vertices jitter by up to 0.02 over the step: no particle ends on the wrong side; a clear
// path (no contact) ends where it would have; the old check leaks some.
TEST(MembraneSweep, RandomFastPathsNeverEndOnTheWrongSide) {
  const auto mesh = biofsi::membrane::icosphere(3, R);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto random = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  const Eigen::Matrix3Xd start = mesh.vertices();
  Eigen::Matrix3Xd end = start;
  const Vec3 drift(0.01, -0.02, 0.03);
  for (Eigen::Index k = 0; k < end.cols(); ++k) end.col(k) += drift + 0.02 * random();
  MembraneSweep sweep(mesh);
  sweep.update(start, end, dt);
  const MembraneSurface before = surface_at(mesh, start), after = surface_at(mesh, end);
  int contacts = 0, old_leaks = 0, pinned = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec3 p0 = (R + 0.6 * u(rng)) * random().normalized();
    const int side = before.inside(p0) ? -1 : 1;
    const Vec3 p1 = p0 + 1.2 * std::abs(u(rng)) * random().normalized();
    const MembraneSweep::Path path = sweep.resolve(p0, p1, side);
    ASSERT_EQ(after.inside(path.position), side < 0) << "trial " << trial;
    if (path.contacts == 0) {
      EXPECT_EQ(path.position, p1);
    }
    contacts += path.contacts > 0, pinned += path.pinned;
    if (after.inside(old_check(after, p1, side)) != (side < 0)) ++old_leaks;
  }
  EXPECT_GT(contacts, 2000);  // the paths did meet the membrane, often
  EXPECT_EQ(pinned, 0);
  EXPECT_GT(old_leaks, 0);
}
