// Static checks of the filament forces against analytic mechanics.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <boost/math/tools/roots.hpp>

#include "filament_test_setups.hpp"
#include "structure/filament.hpp"

using namespace biofsi::structure;
using biofsi::structure::testing::relax;
using biofsi::structure::testing::unit_filament;

namespace {

// Points on a circle of radius R through the base, tangent to the normal (z) there,
// curving towards +x: X(s) = R (1 - cos(s/R), 0, sin(s/R)); centre (R, 0, 0).
Filament::Points arc(const FilamentParameters& p, double radius) {
  Filament::Points x(3, p.segments + 1);
  const double ds = p.length / p.segments;
  for (int i = 0; i <= p.segments; ++i) {
    const double phi = i * ds / radius;
    x.col(i) = Eigen::Vector3d(radius * (1 - std::cos(phi)), 0.0, radius * std::sin(phi));
  }
  return x;
}

}  // namespace

TEST(FilamentStatics, StraightFilamentWithoutForceStaysAtRest) {
  for (auto base : {BaseCondition::Hinged, BaseCondition::Clamped, BaseCondition::RotationalSpring}) {
    Filament f(unit_filament(16, base));
    const Filament::Points start = f.positions();
    for (int k = 0; k < 2000; ++k) f.step(0.9 * f.critical_time_step());
    // Only round-off of the collinear points i * ds (a K_s * 1e-16 tension) may act.
    EXPECT_LT((f.positions() - start).cwiseAbs().maxCoeff(), 1e-14) << static_cast<int>(base);
    EXPECT_LT(f.velocities().cwiseAbs().maxCoeff(), 1e-11) << static_cast<int>(base);
  }
}

// Interior points of a circular arc: -K_b X_ssss = -K_b kappa^4 (X - c) and |X_ss| = kappa,
// both to second order in ds (the stencil on the circle gives the factor
// (2 - 2 cos(ds kappa))^2 / (ds kappa)^4 = 1 - (ds kappa)^2 / 6 + ...).
TEST(FilamentStatics, BendingForceOfCircularArc) {
  const double radius = 0.7, kappa = 1.0 / radius;
  double previous_error = 0.0;
  for (int segments : {16, 32}) {
    auto p = unit_filament(segments, BaseCondition::Clamped);
    p.stretching = 0.0;  // bending only
    Filament f(p, arc(p, radius));
    Filament::Points force;
    f.elastic_force_density(force);
    const Eigen::Vector3d centre(radius, 0.0, 0.0);
    double error = 0.0;
    for (int i = 2; i <= segments - 2; ++i) {
      const Eigen::Vector3d expected = -p.bending * std::pow(kappa, 4) * (f.positions().col(i) - centre);
      error = std::max(error, (force.col(i) - expected).norm() / expected.norm());
    }
    const double dsk = f.ds() * kappa;
    EXPECT_LT(error, 0.2 * dsk * dsk) << segments;
    if (previous_error > 0) {
      EXPECT_NEAR(previous_error / error, 4.0, 0.1);
    }
    previous_error = error;

    const auto d = f.diagnostics();
    for (int i = 0; i < segments; ++i) {  // the clamped ghost gives the base value too
      EXPECT_NEAR(d.curvature_magnitude[i], kappa, 0.1 * kappa * dsk * dsk) << i;
      EXPECT_GT(d.curvature[i], 0.0) << "curving towards +x is positive";
    }
    EXPECT_EQ(d.curvature_magnitude[segments], 0.0);  // the free tip
    // Trapezoid weights with the free tip's kappa = 0: the last half segment is missing.
    EXPECT_NEAR(d.bending_energy, 0.5 * p.bending * kappa * kappa * (p.length - 0.5 * f.ds()),
                0.1 * kappa * kappa * p.length * dsk * dsk);
  }
}

// Clamped cantilever under a uniform transverse load q: Euler-Bernoulli w(L) = q L^4/(8 K_b).
// The damped filament relaxes to the static state (the first mode is critically damped).
TEST(FilamentStatics, ClampedCantileverTipDeflection) {
  const double q = 1e-3;  // w/L ~ 1e-4: geometric nonlinearity negligible
  double previous_error = 0.0;
  for (int segments : {16, 32}) {
    auto p = unit_filament(segments, BaseCondition::Clamped);
    p.damping = 2.0 * 3.516;  // 2 omega_1 sqrt(rho_d K_b) / L^2
    Filament f(p);
    f.set_uniform_external_force_density(Eigen::Vector3d(q, 0.0, 0.0));
    relax(f, 12.0);
    const double expected = q / (8.0 * p.bending);
    const double error = std::abs(f.diagnostics().tip_deflection_signed - expected) / expected;
    EXPECT_LT(f.velocities().norm(), 1e-10);
    if (previous_error > 0) {
      EXPECT_LT(error, 5e-3);
      EXPECT_LT(error, previous_error / 3.0) << "second-order convergence expected";
    }
    previous_error = error;
  }
}

// A horizontal tip load F on a stiff filament with a basal spring: the static moment
// balance about the base is F h = M(theta) (h the tip height). For a nearly rigid rod
// h = L cos(theta), so theta is the root of F L cos(theta) = M(theta).
TEST(FilamentStatics, BasalSpringBalancesTipLoadMoment) {
  for (auto angle : {SpringAngle::FirstSegment, SpringAngle::AtWall}) {
    for (auto units : {SpringUnits::MomentPerRadian, SpringUnits::ForceAtLength}) {
      for (double direction : {1.0, -1.0}) {
        auto p = unit_filament(16, BaseCondition::RotationalSpring);
        p.length = units == SpringUnits::ForceAtLength ? 2.0 : 1.0;
        p.bending = 400.0;
        p.stretching = 1e5;
        p.spring.units = units;
        p.spring_angle = angle;
        const double theta_target = 0.3;
        // Critical damping of the rigid swing about the base (inertia rho_d L^3 / 3).
        const double inertia = p.length * p.length * p.length / 3.0;
        const double omega = std::sqrt(p.spring.stiffness(theta_target, p.length) / inertia);
        p.damping = 2.0 * omega;
        const double force = p.spring.moment(theta_target, p.length) / (p.length * std::cos(theta_target));

        Filament f(p);
        f.add_point_force(p.segments, Eigen::Vector3d(direction * force, 0.0, 0.0));
        relax(f, 30.0 / omega);
        const auto d = f.diagnostics();
        const double theta_segment = std::abs(d.basal_angle);
        const double theta = angle == SpringAngle::AtWall ? std::abs(d.basal_angle_at_wall) : theta_segment;
        const std::string label = "angle " + std::to_string(static_cast<int>(angle)) + " units " +
                                  std::to_string(static_cast<int>(units)) + " direction " + std::to_string(direction);
        EXPECT_GT(d.basal_angle * direction, 0.0) << "theta takes the sign of the deflection";

        // Discrete moment balance about the base: the spring ghost's force on point 1,
        // -(M/ds) N0, has the moment M |X_1 - X_0| / ds cos(theta_segment - theta);
        // tension and bending are torque-free.
        const double first = (f.positions().col(1) - f.positions().col(0)).norm() / f.ds();
        EXPECT_NEAR(force * d.tip_height, p.spring.moment(theta, p.length) * first * std::cos(theta_segment - theta),
                    1e-6 * force * p.length)
            << label;

        // Root of the rigid-rod balance (bending adds ~F L^3/(3 K_b) to the tip path).
        auto balance = [&](double t) { return force * p.length * std::cos(t) - p.spring.moment(t, p.length); };
        boost::math::tools::eps_tolerance<double> tol(40);
        const auto root = boost::math::tools::bisect(balance, 0.0, 1.0, tol);
        EXPECT_NEAR(theta, 0.5 * (root.first + root.second), 2e-3 * theta_target) << label;
        // The ghost point imposes K_b kappa(0) = M(theta).
        EXPECT_NEAR(d.curvature_magnitude[0] * p.bending, p.spring.moment(theta, p.length), 1e-12) << label;
      }
    }
  }
}

// Linear spring (M = k_r theta) and a small tip load F: Euler-Bernoulli with a compliant
// base gives theta(0) = F L / k_r and w(L) = F L^2 / k_r + F L^3 / (3 K_b). Here
// k_r L / K_b = 11, the Table 4.1 ratio under the ForceAtLength reading. The spring angle
// taken from the first segment (at s = ds/2) makes the tip first order in ds; taken at
// the wall through the ghost it is second order.
TEST(FilamentStatics, SpringCantileverConvergesWithTheExpectedOrder) {
  const double k_r = 11.0, force = 1e-4;
  const double w_exact = force / k_r + force / 3.0, theta_exact = force / k_r;
  for (auto angle : {SpringAngle::FirstSegment, SpringAngle::AtWall}) {
    std::vector<double> errors;
    for (int segments : {10, 20, 40}) {
      auto p = unit_filament(segments, BaseCondition::RotationalSpring);
      p.stretching = 1e4;
      p.spring = BasalSpring{k_r, 0.0, SpringUnits::MomentPerRadian};
      p.spring_angle = angle;
      p.damping = 4.0;  // near-critical for the first mode (omega_1 ~ 3)
      Filament f(p);
      f.add_point_force(segments, Eigen::Vector3d(force, 0.0, 0.0));
      relax(f, 20.0);
      const auto d = f.diagnostics();
      errors.push_back(std::abs(d.tip_deflection_signed - w_exact) / w_exact);
      const double spring_theta = angle == SpringAngle::AtWall ? d.basal_angle_at_wall : d.basal_angle;
      EXPECT_NEAR(spring_theta, theta_exact, 1e-6 * theta_exact);  // the global balance
    }
    const double order = std::log2(errors[1] / errors[2]);
    if (angle == SpringAngle::FirstSegment) {
      EXPECT_NEAR(order, 1.0, 0.1);
      EXPECT_GT(errors[1], 0.03) << "5.8 % at N_b = 20";
    } else {
      EXPECT_NEAR(order, 2.0, 0.1);
      EXPECT_LT(errors[1], 2e-3);
    }
  }
}

// Rigid rotation about the base: angles, heights and the tip angular speed are exact.
TEST(FilamentStatics, DiagnosticsOfRigidRotation) {
  auto p = unit_filament(10, BaseCondition::Hinged);
  Filament f(p);  // the reference: straight along the normal
  const double phi = 0.4, omega = -1.7;
  const Eigen::Vector3d dir(std::sin(phi), 0.0, std::cos(phi));
  Filament::Points x = straight_configuration(p, dir), u(3, x.cols());
  for (Eigen::Index i = 0; i < x.cols(); ++i) u.col(i) = omega * f.binormal().cross(x.col(i));
  f.set_state(x, u);
  const auto d = f.diagnostics();
  EXPECT_NEAR(d.basal_angle, phi, 1e-14);
  EXPECT_NEAR(d.tip_angular_speed, omega, 1e-14);
  EXPECT_NEAR(d.tip_height, std::cos(phi), 1e-14);
  EXPECT_NEAR(d.max_height, std::cos(phi), 1e-14);
  EXPECT_NEAR(d.tip_deflection_signed, std::sin(phi), 1e-14);
  EXPECT_NEAR(d.tip_deflection, std::sin(phi), 1e-14);
  EXPECT_NEAR(d.max_curvature, 0.0, 1e-12);
  EXPECT_NEAR(d.max_stretch, 0.0, 1e-14);
  EXPECT_NEAR(d.kinetic_energy, 0.5 * omega * omega / 3.0, 0.01);  // trapezoid: 1/3 + ds^2/6
}
