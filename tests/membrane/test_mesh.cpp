// The icosphere and red-cell meshes: counts, topology (Euler characteristic, closed,
// consistent outward orientation), and area/volume against the exact surfaces.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include "membrane/geometry.hpp"
#include "membrane/icosphere.hpp"
#include "membrane/red_cell.hpp"

using namespace biofsi::membrane;

TEST(Icosphere, CountsAndEulerCharacteristic) {
  for (int level = 0; level <= 4; ++level) {
    const TriangleMesh mesh = icosphere(level, 2.0);
    const int n = 1 << (2 * level);
    EXPECT_EQ(mesh.vertex_count(), 10 * n + 2);
    EXPECT_EQ(mesh.vertex_count(), icosphere_vertex_count(level));
    EXPECT_EQ(static_cast<int>(mesh.edges().size()), 30 * n);
    EXPECT_EQ(static_cast<int>(mesh.triangles().size()), 20 * n);
    EXPECT_EQ(mesh.euler_characteristic(), 2);
    EXPECT_TRUE(mesh.is_closed());
    EXPECT_EQ(mesh.dihedrals().size(), mesh.edges().size());
  }
}

TEST(Icosphere, VerticesOnTheSphereAndNormalsOutward) {
  const Eigen::Vector3d centre(1.0, -2.0, 0.5);
  const TriangleMesh mesh = icosphere(3, 4.5, centre);
  for (Eigen::Index i = 0; i < mesh.vertices().cols(); ++i)
    EXPECT_NEAR((mesh.vertices().col(i) - centre).norm(), 4.5, 1e-12);
  const auto& x = mesh.vertices();
  for (const auto& [a, b, c] : mesh.triangles()) {
    const Eigen::Vector3d centroid = (x.col(a) + x.col(b) + x.col(c)) / 3.0 - centre;
    EXPECT_GT(area_vector(x.col(a), x.col(b), x.col(c)).dot(centroid), 0.0);
  }
}

TEST(Icosphere, DihedralsAreTwoStoredTrianglesSharingAnEdge) {
  const TriangleMesh mesh = icosphere(2, 1.0);
  std::set<std::array<int, 3>> stored;  // every cyclic rotation of every triangle
  for (const auto& [a, b, c] : mesh.triangles())
    for (const std::array<int, 3>& t : {std::array{a, b, c}, std::array{b, c, a}, std::array{c, a, b}})
      stored.insert(t);
  for (const auto& [a, b, c, d] : mesh.dihedrals()) {
    EXPECT_TRUE(stored.count({a, b, c})) << a << " " << b << " " << c;
    EXPECT_TRUE(stored.count({d, c, b})) << d << " " << c << " " << b;
    EXPECT_NE(a, d);
  }
}

// Area and volume converge to 4 pi R^2 and 4/3 pi R^3 at second order (error ~ h^2 ~ 4^-k).
TEST(Icosphere, AreaAndVolumeConvergeAtSecondOrder) {
  const double R = 3.0;
  double previous_area = NAN, previous_volume = NAN;
  for (int level = 2; level <= 5; ++level) {
    const TriangleMesh mesh = icosphere(level, R);
    const double area_error = 4.0 * std::numbers::pi * R * R - surface_area(mesh.vertices(), mesh);
    const double volume_error = 4.0 / 3.0 * std::numbers::pi * R * R * R - enclosed_volume(mesh.vertices(), mesh);
    EXPECT_GT(area_error, 0.0);  // inscribed polyhedron
    EXPECT_GT(volume_error, 0.0);
    if (level > 2) {
      EXPECT_NEAR(previous_area / area_error, 4.0, 0.3) << "level " << level;
      EXPECT_NEAR(previous_volume / volume_error, 4.0, 0.3) << "level " << level;
    }
    previous_area = area_error, previous_volume = volume_error;
  }
  const TriangleMesh fine = icosphere(5, R);
  EXPECT_NEAR(enclosed_volume(fine.vertices(), fine) / (4.0 / 3.0 * std::numbers::pi * R * R * R), 1.0, 2e-3);
}

TEST(TriangleMesh, VolumeDoesNotDependOnTheOrigin) {
  const TriangleMesh mesh = icosphere(2, 1.0);
  const Eigen::Matrix3Xd shifted = mesh.vertices().colwise() + Eigen::Vector3d(5, -7, 3);
  EXPECT_NEAR(enclosed_volume(shifted, mesh), enclosed_volume(mesh.vertices(), mesh), 1e-12);
}

TEST(TriangleMesh, RejectsBadInput) {
  EXPECT_THROW(icosphere(-1, 1.0), std::invalid_argument);
  EXPECT_THROW(icosphere(9, 1.0), std::invalid_argument);
  EXPECT_THROW(icosphere(1, 0.0), std::invalid_argument);
  const TriangleMesh good = icosphere(1, 1.0);
  std::vector<Triangle> flipped = good.triangles();
  std::swap(flipped[3][0], flipped[3][1]);
  EXPECT_THROW(TriangleMesh(good.vertices(), flipped), std::invalid_argument);
  std::vector<Triangle> out_of_range = good.triangles();
  out_of_range[0][2] = good.vertex_count();
  EXPECT_THROW(TriangleMesh(good.vertices(), out_of_range), std::invalid_argument);
  EXPECT_THROW(TriangleMesh(good.vertices(), {{0, 0, 1}}), std::invalid_argument);
}

TEST(TriangleMesh, OpenPatchHasBoundaryEdgesAndNoVolume) {
  Eigen::Matrix3Xd x(3, 4);
  x << 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0;
  const TriangleMesh patch(x, {{0, 1, 2}, {2, 1, 3}});
  EXPECT_EQ(patch.edges().size(), 5u);
  EXPECT_EQ(patch.dihedrals().size(), 1u);
  EXPECT_FALSE(patch.is_closed());
  EXPECT_THROW(enclosed_volume(x, patch), std::invalid_argument);
}

// The mapped red cell against the Evans-Fung surface of revolution, integrated over the
// polar angle beta of the unit sphere the mesh comes from: rho = D0/2 sin(beta),
// z = D0 cos(beta) g(sin^2(beta)/4), g(u) = a0 + a1 u + a2 u^2.
TEST(RedCell, AreaAndVolumeMatchTheEvansFungSurface) {
  const EvansFungShape s;
  const double R = s.diameter / 2.0, pi = std::numbers::pi;
  auto g = [&](double u) { return s.a0 + s.a1 * u + s.a2 * u * u; };
  auto dg = [&](double u) { return s.a1 + 2.0 * s.a2 * u; };
  auto rho = [&](double b) { return R * std::sin(b); };
  auto drho = [&](double b) { return R * std::cos(b); };
  auto dz = [&](double b) {
    const double u = std::sin(b) * std::sin(b) / 4.0;
    return s.diameter * (-std::sin(b) * g(u) + std::cos(b) * dg(u) * std::sin(b) * std::cos(b) / 2.0);
  };
  using boost::math::quadrature::gauss_kronrod;
  const double area =
      2.0 * gauss_kronrod<double, 61>::integrate(
                [&](double b) { return 2.0 * pi * rho(b) * std::hypot(drho(b), dz(b)); }, 0.0, pi / 2, 10, 1e-12);
  const double volume = 2.0 * gauss_kronrod<double, 61>::integrate(
                                  [&](double b) { return -pi * rho(b) * rho(b) * dz(b); }, 0.0, pi / 2, 10, 1e-12);
  EXPECT_NEAR(area, 135.0, 2.0);  // the published ~135 um^2 and ~94 um^3
  EXPECT_NEAR(volume, 94.0, 2.0);
  const TriangleMesh mesh = red_cell_mesh(5, s);
  EXPECT_TRUE(mesh.is_closed());
  EXPECT_EQ(mesh.euler_characteristic(), 2);
  EXPECT_NEAR(surface_area(mesh.vertices(), mesh) / area, 1.0, 3e-3);
  EXPECT_NEAR(enclosed_volume(mesh.vertices(), mesh) / volume, 1.0, 3e-3);
  const double extent = mesh.vertices().row(0).maxCoeff() - mesh.vertices().row(0).minCoeff();
  EXPECT_LE(extent, s.diameter + 1e-12);
  EXPECT_GT(extent, 0.999 * s.diameter);
}
