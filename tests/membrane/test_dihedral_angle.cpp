// The bending angle of two triangles: value and sign on known hinges, and its analytic
// gradient against central differences over the whole range of angles.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "membrane/dihedral_angle.hpp"
#include "membrane/icosphere.hpp"

using namespace biofsi::membrane;
using Eigen::Vector3d;

namespace {
// The shared edge b = 0 -> c = e_y; a in the x-y plane at -x; d rotated by (pi - alpha)
// around the edge from a's side, so the hinge is bent by alpha (alpha > 0: d below the
// plane of (a, b, c), whose outward normal (b-a) x (c-a) is +z: convex).
struct Hinge {
  Vector3d a, b, c, d;
};
Hinge hinge(double alpha) {
  return {Vector3d(-1.0, 0.3, 0.0), Vector3d(0, 0, 0), Vector3d(0, 1, 0),
          Vector3d(std::cos(alpha), 0.6, -std::sin(alpha))};
}
}  // namespace

TEST(DihedralAngle, ValueAndSignOnAHinge) {
  for (double alpha : {0.0, 0.1, 0.7, -0.4, 2.5, -2.9}) {
    const Hinge h = hinge(alpha);
    EXPECT_NEAR(dihedral_angle(h.a, h.b, h.c, h.d), alpha, 1e-13) << alpha;
  }
}

TEST(DihedralAngle, ConvexEverywhereOnASphere) {
  const TriangleMesh mesh = icosphere(3, 2.0);
  const auto& x = mesh.vertices();
  for (const auto& [a, b, c, d] : mesh.dihedrals()) {
    const double theta = dihedral_angle(x.col(a), x.col(b), x.col(c), x.col(d));
    EXPECT_GT(theta, 0.0);
    EXPECT_LT(theta, 0.2);  // ~ edge / R at level 3
  }
}

TEST(DihedralAngle, GradientMatchesCentralDifferences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (double alpha : {0.0, 1e-4, 0.5, -1.2, 2.8, -3.0}) {
    Hinge h = hinge(alpha);
    std::array<Vector3d*, 4> p{&h.a, &h.b, &h.c, &h.d};
    for (Vector3d* v : p) *v += Vector3d(u(rng), u(rng), u(rng));
    const DihedralAngle angle = dihedral_angle_with_gradient(h.a, h.b, h.c, h.d);
    const double theta = dihedral_angle(h.a, h.b, h.c, h.d);
    EXPECT_NEAR(angle.cos_theta, std::cos(theta), 1e-15);
    EXPECT_NEAR(angle.sin_theta, std::sin(theta), 1e-15);
    const double step = 1e-6;
    for (int k = 0; k < 4; ++k)
      for (int axis = 0; axis < 3; ++axis) {
        const double saved = (*p[k])[axis];
        (*p[k])[axis] = saved + step;
        const double up = dihedral_angle(h.a, h.b, h.c, h.d);
        (*p[k])[axis] = saved - step;
        const double down = dihedral_angle(h.a, h.b, h.c, h.d);
        (*p[k])[axis] = saved;
        // Unwrap across +-pi for the folded hinges.
        const double numeric = std::remainder(up - down, 2.0 * std::numbers::pi) / (2.0 * step);
        EXPECT_NEAR(angle.gradient[k][axis], numeric, 1e-7) << "alpha " << alpha << " vertex " << k;
      }
    const Vector3d sum = angle.gradient[0] + angle.gradient[1] + angle.gradient[2] + angle.gradient[3];
    EXPECT_LT(sum.norm(), 1e-12);
  }
}
