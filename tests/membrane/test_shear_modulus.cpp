// The linear elastic moduli of the WLC-POW spring network, measured by small uniform in-plane
// deformations of a flat hexagonal patch of the triangular lattice, against the formula of
// Fedosov et al. (2010): mu0 = (sqrt3 kBT/(4 p l_max x0)) [x0/(2(1-x0)^3) - 1/(4(1-x0)^2) + 1/4]
// + sqrt3 k_p (m+1)/(4 l0^(m+1)), and the area modulus K = 2 mu0 of a stress-free network.
//
// The patch is a hexagon of rings around a vertex; it has the six-fold symmetry of the
// lattice, so its springs are equally split over the three directions and an affine
// deformation stores the energy of the infinite lattice: per spring the lattice area is
// sqrt3 l0^2 / 6. Energy densities of the 2D linear continuum:
//   pure shear diag(1+e, 1-e):  W = 2 mu e^2,
//   simple shear x += g y:      W = mu g^2 / 2,
//   isotropic stretch (1+e) I:  W = 2 K e^2.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>

#include "membrane/wlc_pow.hpp"

using namespace biofsi::membrane;

namespace {

TriangleMesh hexagonal_patch(int rings, double l0) {
  const Eigen::Vector2d e1(l0, 0.0), e2(0.5 * l0, std::sqrt(3.0) / 2.0 * l0);
  std::map<std::pair<int, int>, int> index;
  std::vector<Eigen::Vector3d> points;
  auto inside = [&](int i, int j) { return std::abs(i) <= rings && std::abs(j) <= rings && std::abs(i + j) <= rings; };
  for (int i = -rings; i <= rings; ++i)
    for (int j = -rings; j <= rings; ++j)
      if (inside(i, j)) {
        const Eigen::Vector2d p = i * e1 + j * e2;
        index[{i, j}] = static_cast<int>(points.size());
        points.emplace_back(p.x(), p.y(), 0.0);
      }
  std::vector<Triangle> triangles;
  for (const auto& [ij, v] : index) {
    const auto [i, j] = ij;
    if (inside(i + 1, j) && inside(i, j + 1)) triangles.push_back({v, index[{i + 1, j}], index[{i, j + 1}]});
    if (inside(i + 1, j) && inside(i + 1, j - 1)) triangles.push_back({v, index[{i + 1, j - 1}], index[{i + 1, j}]});
  }
  Eigen::Matrix3Xd x(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t k = 0; k < points.size(); ++k) x.col(static_cast<Eigen::Index>(k)) = points[k];
  return TriangleMesh(x, triangles);
}

// d^2 W / d s^2 at s = 0 for the deformation x -> F(s) x, by central differences.
double energy_density_curvature(const WlcPowSprings& springs, const TriangleMesh& patch, double l0,
                                const std::function<Eigen::Matrix3d(double)>& deformation) {
  const double s = 1e-3;
  auto density = [&](double t) {
    const Eigen::Matrix3Xd x = deformation(t) * patch.vertices();
    return springs.energy(x) / (springs.spring_count() * std::sqrt(3.0) * l0 * l0 / 6.0);
  };
  return (density(s) - 2.0 * density(0.0) + density(-s)) / (s * s);
}

struct Case {
  double x0, m, l0, p;
};

}  // namespace

TEST(WlcPowNetwork, LinearModuliMatchTheFedosovFormula) {
  for (const Case& c : {Case{1.0 / 2.2, 2.0, 0.5, 0.01}, Case{0.3, 2.0, 1.3, 0.2}, Case{0.6, 3.0, 0.8, 0.05}}) {
    const TriangleMesh patch = hexagonal_patch(4, c.l0);
    WlcPowParameters p;
    p.x0 = c.x0, p.exponent_m = c.m, p.persistence_length = c.p, p.kBT = 1.3;
    const WlcPowSprings springs(patch, p);
    const double k_p = stress_free_power_coefficient(c.l0, c.x0, c.p, c.m, p.kBT);
    EXPECT_NEAR(springs.power_coefficient(0), k_p, 1e-12 * k_p);
    const double mu0 = wlc_pow_shear_modulus(c.l0, c.x0, c.p, k_p, c.m, p.kBT);
    const double pure = energy_density_curvature(
                            springs, patch, c.l0,
                            [](double e) { return Eigen::Vector3d(1 + e, 1 - e, 1).asDiagonal().toDenseMatrix(); }) /
                        4.0;
    const double simple = energy_density_curvature(springs, patch, c.l0, [](double g) {
      Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
      F(0, 1) = g;
      return F;
    });
    const double area =
        energy_density_curvature(springs, patch, c.l0,
                                 [](double e) { return ((1 + e) * Eigen::Matrix3d::Identity()).eval(); }) /
        4.0;
    EXPECT_NEAR(pure / mu0, 1.0, 1e-4) << "x0 " << c.x0;
    EXPECT_NEAR(simple / mu0, 1.0, 1e-4) << "x0 " << c.x0;
    EXPECT_NEAR(area / (2.0 * mu0), 1.0, 1e-4) << "x0 " << c.x0;
  }
}

TEST(WlcPowNetwork, PersistenceLengthForATargetModulus) {
  const double mu0 = 1472.0, l0 = 0.49, x0 = 1.0 / 2.2;
  const double p = persistence_for_shear_modulus(mu0, l0, x0, 2.0, 1.0);
  const double k_p = stress_free_power_coefficient(l0, x0, p, 2.0, 1.0);
  EXPECT_NEAR(wlc_pow_shear_modulus(l0, x0, p, k_p, 2.0, 1.0), mu0, 1e-9 * mu0);
  // The springs built from the target (p not given) have that modulus, measured.
  const TriangleMesh patch = hexagonal_patch(3, l0);
  WlcPowParameters target;
  target.shear_modulus = mu0;
  const WlcPowSprings springs(patch, target);
  EXPECT_NEAR(springs.persistence_length(0), p, 1e-9 * p);
  const double simple = energy_density_curvature(springs, patch, l0, [](double g) {
    Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
    F(0, 1) = g;
    return F;
  });
  EXPECT_NEAR(simple / mu0, 1.0, 1e-4);
}

// Eq. 85 corrected (INTERPRETATIONS.md: Membrane: WLC energy (eq. 85)): d/dl of
// (kBT l_max/4p)(3x^2 - 2x^3)/(1-x) is the F10 force (kBT/p)[1/(4(1-x)^2) - 1/4 + x]; the
// printed 3x - 2x^3 would not be.
TEST(WlcPowSpring, EnergyDerivativeIsTheFedosovForce) {
  const double l_max = 2.0, p = 0.3, k_p = 0.7, m = 2.0, kBT = 1.5;
  for (double l : {0.2, 0.9, 1.5, 1.9}) {
    const double h = 1e-6;
    const double numeric =
        (wlc_pow_energy(l + h, l_max, p, k_p, m, kBT) - wlc_pow_energy(l - h, l_max, p, k_p, m, kBT)) / (2 * h);
    const double x = l / l_max;
    const double fedosov = kBT / p * (1.0 / (4.0 * (1 - x) * (1 - x)) - 0.25 + x) - k_p / (l * l);
    EXPECT_NEAR(numeric, fedosov, 1e-6 * std::abs(fedosov) + 1e-8) << l;
    EXPECT_NEAR(wlc_pow_tension(l, l_max, p, k_p, m, kBT), fedosov, 1e-12 * std::abs(fedosov));
  }
  EXPECT_THROW(wlc_pow_tension(l_max, l_max, p, k_p, m, kBT), std::domain_error);
}
