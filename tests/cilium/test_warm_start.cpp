// The warm start (cilium/warm_start.hpp): a state carried onto the same resolution comes
// back unchanged; onto another resolution and tau the flow keeps the exact Womersley
// profile and wall shear stress it had, and the cilium keeps its shape and stays
// inextensible; another case is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "analysis/wall_shear.hpp"
#include "cilium/warm_start.hpp"

using namespace biofsi;
using cilium::CiliumChannel;
using cilium::Footprint;

namespace {

cilium::Resolution grid(int n, double tau) {
  cilium::Resolution r;
  r.cells_per_length = n;
  r.tau = tau;
  return r;
}

cilium::PhysicalParameters without_cilium() {
  cilium::PhysicalParameters p;
  p.with_cilium = false;
  return p;
}

// Points on a circle of radius R in the x-z plane through the base, tangent to the wall
// normal there, with chords of exactly ds: an inextensible bent cilium.
Eigen::Matrix3Xd arc(const CiliumChannel& ch, double radius) {
  const auto& f = ch.filament();
  const Eigen::Index n = f.points();
  const double ds = f.parameters().length / double(f.parameters().segments);
  const double dphi = 2 * std::asin(0.5 * ds / radius);
  Eigen::Matrix3Xd x(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double phi = double(i) * dphi;
    x.col(i) = f.parameters().base_position + Eigen::Vector3d(radius * (1 - std::cos(phi)), 0, radius * std::sin(phi));
  }
  return x;
}

TEST(WarmStart, OntoTheSameResolutionGivesTheStateBack) {
  CiliumChannel source(without_cilium(), grid(5, 2.0), Footprint::full_box);
  source.steps(3000);  // a quarter of a period: a sheared, accelerating flow
  CiliumChannel target(without_cilium(), grid(5, 2.0), Footprint::full_box);
  cilium::warm_start(source, target);
  const auto& e = source.setup().extent;
  double worst_u = 0, worst_s = 0, worst_rho = 0, max_u = 0, max_s = 0;
  for (int z = 0; z < e.nz; ++z)
    for (int y = 0; y < e.ny; ++y)
      for (int x = 0; x < e.nx; ++x) {
        const auto a = source.fluid().moments(x, y, z), b = target.fluid().moments(x, y, z);
        const auto sa = source.fluid().deviatoric_stress(x, y, z), sb = target.fluid().deviatoric_stress(x, y, z);
        max_u = std::max(max_u, std::abs(a.u[0]));
        worst_u = std::max(worst_u, std::abs(a.u[0] - b.u[0]));
        worst_rho = std::max(worst_rho, std::abs(a.rho - b.rho));
        for (int k = 0; k < 6; ++k) {
          max_s = std::max(max_s, std::abs(sa[k]));
          worst_s = std::max(worst_s, std::abs(sa[k] - sb[k]));
        }
      }
  ASSERT_GT(max_u, 0);
  EXPECT_LE(worst_u, 1e-12 * max_u);
  EXPECT_LE(worst_s, 1e-10 * max_s);
  EXPECT_LE(worst_rho, 1e-13);
}

// Womersley at Wo = 0.6 (exact: womersley/check.cpp) after one period at N = 10, tau 2,
// carried onto N = 20, tau 1.2: the velocity profile and the WSS stay the exact ones to
// within the source's own discretisation error plus linear interpolation's O(dx^2).
// Measured: velocity relative L2 6.2e-4 (the source's own 1.6e-4, validate_womersley),
// WSS 1.7e-6 relative (the source's 2.9e-6); the bounds leave a factor ~3 and ~50, far
// below what a flow rebuilt from rest or without its stress would give (100 %).
TEST(WarmStart, OntoAFinerGridKeepsTheWomersleyFlow) {
  using cd = std::complex<double>;
  CiliumChannel source(without_cilium(), grid(10, 2.0));
  const long period = std::lround(source.setup().period);
  source.steps(period + period / 4);  // the drive's peak: sin = 1
  CiliumChannel target(without_cilium(), grid(20, 1.2));
  cilium::warm_start(source, target);
  const auto& s = target.setup();
  const double nu = s.units.lattice_viscosity(), D = 2.0 * s.extent.nz, w = 2 * std::numbers::pi / s.period;
  const double t = 0.25 * s.period;  // the same phase in the target's steps
  const cd k = std::sqrt(cd(0, w / nu));
  double num = 0, den = 0;
  for (int z = 0; z < s.extent.nz; ++z) {
    const cd U = s.drive_amplitude / cd(0, w) * (1.0 - std::cosh(k * (z + 0.5 - D / 2)) / std::cosh(k * (0.5 * D)));
    const double exact = std::imag(U * std::exp(cd(0, w * t)));
    const double u = target.fluid().moments(0, 0, z).u[0];
    num += (u - exact) * (u - exact);
    den += exact * exact;
  }
  EXPECT_LT(std::sqrt(num / den), 2e-3) << "velocity profile against the exact one";
  const cd C = nu * s.drive_amplitude * k * std::tanh(k * (0.5 * D)) / cd(0, w);
  const double wss_exact = std::imag(C * std::exp(cd(0, w * t)));
  const double wss = analysis::wall_shear(target.fluid(), boundary::Face::zmin).tx[0];
  EXPECT_NEAR(wss, wss_exact, 1e-4 * std::abs(wss_exact)) << "the stress is carried, not rebuilt from rest";
}

TEST(WarmStart, TheCiliumKeepsItsShapeAndLength) {
  cilium::PhysicalParameters p;
  CiliumChannel source(p, grid(10, 2.0));
  const double radius = 1.5 * source.filament().parameters().length;  // 1.5 L, in source cells
  source.place_cilium(arc(source, radius));
  {  // onto the same grid: the same points
    CiliumChannel same(p, grid(10, 2.0));
    cilium::warm_start(source, same);
    EXPECT_LT((same.filament().positions() - source.filament().positions()).cwiseAbs().maxCoeff(), 1e-12);
  }
  CiliumChannel target(p, grid(20, 2.0));
  cilium::warm_start(source, target);
  const auto& x = target.filament().positions();
  const Eigen::Vector3d base = target.filament().parameters().base_position;
  const double r_target = 2.0 * radius;  // the same 1.5 L in target cells
  const Eigen::Vector3d centre = base + Eigen::Vector3d(r_target, 0, 0);
  double off_circle = 0, off_length = 0;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    off_circle = std::max(off_circle, std::abs((x.col(i) - centre).norm() - r_target));
    if (i > 0) off_length = std::max(off_length, std::abs((x.col(i) - x.col(i - 1)).norm() - 1.0));
  }
  EXPECT_LT(off_circle, 1e-3 * r_target) << "on the source's circle";
  EXPECT_LT(off_length, 1e-12) << "every segment exactly ds: inextensible";
  EXPECT_EQ((x.col(0) - base).norm(), 0.0);
}

TEST(WarmStart, RefusesAnotherCase) {
  cilium::PhysicalParameters p;
  CiliumChannel source(p, grid(5, 2.0));
  p.womersley = 1.5;
  CiliumChannel other(p, grid(10, 2.0));
  EXPECT_THROW(cilium::warm_start(source, other), std::invalid_argument);
}

}  // namespace
