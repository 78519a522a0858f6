// Lattice units: hand-computed numbers for the thesis 4.1 baseline, round
// trips SI -> lattice -> SI, and dimensionless numbers that must not change.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "units/dimensionless.hpp"
#include "units/lattice_units.hpp"

namespace biofsi::units {
namespace {

// Table 4.1 baseline: D = 24 um, nu = 1.2e-6 m^2/s, rho = 1000 kg/m^3;
// here D spans 80 cells (dx = 0.3 um) and tau = 2.
constexpr double D = 24e-6, nu = 1.2e-6, rho = 1000;
LatticeUnits baseline() { return LatticeUnits::from_tau({D, 80}, nu, rho, 2.0); }

TEST(LatticeUnits, TimeStepFromTauByHand) {
  const LatticeUnits u = baseline();
  EXPECT_DOUBLE_EQ(u.dx(), 3e-7);
  // eq. 11: dt = (tau - 1/2) c_s^2 dx^2 / nu = 1.5 / 3 * 9e-14 / 1.2e-6 = 3.75e-8 s.
  EXPECT_NEAR(u.dt(), 3.75e-8, 1e-22);
  EXPECT_DOUBLE_EQ(u.lattice_viscosity(), 0.5);
  EXPECT_NEAR(u.to_lattice(nu, dim::kinematic_viscosity), 0.5, 1e-15);  // nu dt / dx^2
  EXPECT_DOUBLE_EQ(u.tau(), 2.0);
}

TEST(LatticeUnits, TimeStepFromMachByHand) {
  // u = 0.01 m/s at Ma = 0.1: u_lb = 0.1/sqrt(3), dt = u_lb dx / u = 1.7320508e-6 s,
  // tau = 1/2 + 3 nu dt / dx^2 = 0.5 + 69.282032.
  const LatticeUnits u = LatticeUnits::from_mach({D, 80}, nu, rho, 0.01, 0.1);
  EXPECT_NEAR(u.dt(), 1.7320508075688772e-6, 1e-21);
  EXPECT_NEAR(u.tau(), 0.5 + 69.28203230275509, 1e-10);
  EXPECT_NEAR(u.mach(0.01), 0.1, 1e-15);
  // The same set-up built from that tau gives the same dt.
  EXPECT_NEAR(LatticeUnits::from_tau({D, 80}, nu, rho, u.tau()).dt(), u.dt(), 1e-20);
}

TEST(LatticeUnits, BaselineFlowInLatticeUnitsByHand) {
  const LatticeUnits u = baseline();
  // u0 = 0.01 m/s -> 0.01 * 3.75e-8 / 3e-7 = 1.25e-3; Ma = 1.25e-3 sqrt(3).
  EXPECT_NEAR(u.to_lattice(0.01, dim::velocity), 1.25e-3, 1e-17);
  EXPECT_NEAR(u.mach(0.01), 1.25e-3 * std::sqrt(3.0), 1e-16);
  // A = 1e6/6 Pa/m -> A dt^2 / (rho dx) = 7.8125e-7, which is also 8 u nu / D^2 in lattice units.
  EXPECT_NEAR(u.to_lattice(1e6 / 6, dim::pressure_gradient), 7.8125e-7, 1e-20);
  EXPECT_NEAR(u.to_lattice(1e6 / 6, dim::force_density), 8 * 1.25e-3 * 0.5 / (80.0 * 80.0), 1e-20);
  // f = 375/pi Hz -> f dt = 4.4762e-6 per step: 2.234e5 steps per period.
  EXPECT_NEAR(1 / u.to_lattice(375 / std::numbers::pi, dim::frequency), 223402.144, 1e-3);
  // A 1 pN force: F dt^2 / (rho dx^4) = 1e-12 * 1.40625e-15 / (1000 * 8.1e-27) = 1.7361111e-4.
  EXPECT_NEAR(u.to_lattice(1e-12, dim::force), 1.7361111111111e-4, 1e-16);
  // K_b = 1.5e-23 N m^2: K dt^2 / (rho dx^6) = 0.028935185.
  EXPECT_NEAR(u.to_lattice(1.5e-23, dim::bending_rigidity), 0.0289351851851852, 1e-15);
  EXPECT_NEAR(u.to_lattice(24e-6, dim::length), 80, 1e-12);
  EXPECT_NEAR(u.to_lattice(3.75e-6, dim::time), 100, 1e-10);
  EXPECT_NEAR(u.to_lattice(rho, dim::density), 1, 1e-15);
}

TEST(LatticeUnits, RoundTripsForEveryDimension) {
  const LatticeUnits u = LatticeUnits::from_mach({8e-6, 60}, 3.3e-6, 1025, 2e-3, 0.05);
  const Dimension all[] = {dim::length,
                           dim::time,
                           dim::mass,
                           dim::velocity,
                           dim::acceleration,
                           dim::frequency,
                           dim::density,
                           dim::force,
                           dim::force_density,
                           dim::pressure_gradient,
                           dim::pressure,
                           dim::kinematic_viscosity,
                           dim::dynamic_viscosity,
                           dim::energy,
                           dim::bending_rigidity,
                           dim::power_law_consistency(0.5),
                           dim::power_law_consistency(1.5)};
  for (const Dimension d : all)
    for (const double x : {1e-12, 0.37, 42.0, -5e3}) {
      EXPECT_NEAR(u.to_si(u.to_lattice(x, d), d), x, 1e-14 * std::abs(x));
      EXPECT_NEAR(u.to_lattice(u.to_si(x, d), d), x, 1e-14 * std::abs(x));
    }
}

TEST(LatticeUnits, DerivedDimensionsAreConsistent) {
  const LatticeUnits u = baseline();
  const double L = 5e-6, T = 2e-4, M = 3e-15;
  const auto lat = [&](double v, Dimension d) { return u.to_lattice(v, d); };
  EXPECT_NEAR(lat(L / T, dim::velocity), lat(L, dim::length) / lat(T, dim::time), 1e-12 * lat(L / T, dim::velocity));
  EXPECT_NEAR(lat(M * L / (T * T), dim::force),
              lat(M, dim::mass) * lat(L, dim::length) / std::pow(lat(T, dim::time), 2),
              1e-12 * lat(M * L / (T * T), dim::force));
  // The viscosity conversion is the power-law consistency with n = 1 (m = nu).
  EXPECT_DOUBLE_EQ(u.scale(dim::power_law_consistency(1)), u.scale(dim::kinematic_viscosity));
  // Pressure gradient = pressure / length.
  EXPECT_NEAR(u.scale(dim::pressure_gradient), u.scale(dim::pressure) / u.scale(dim::length),
              1e-12 * u.scale(dim::pressure_gradient));
}

TEST(LatticeUnits, DimensionlessNumbersAreTheSameInBothSystems) {
  const LatticeUnits u = baseline();
  const double u0 = 0.01, f = 119.366, n = 0.7, m = 2e-5;  // m in m^2 s^(n-2)
  const double D_lb = u.to_lattice(D, dim::length), u_lb = u.to_lattice(u0, dim::velocity);
  const double nu_lb = u.lattice_viscosity(), f_lb = u.to_lattice(f, dim::frequency);
  EXPECT_NEAR(reynolds(u_lb, D_lb, nu_lb), reynolds(u0, D, nu), 1e-12);
  EXPECT_NEAR(womersley(D_lb, f_lb, nu_lb), womersley(D, f, nu), 1e-12);
  EXPECT_NEAR(reynolds_power_law(u_lb, D_lb, u.to_lattice(m, dim::power_law_consistency(n)), n),
              reynolds_power_law(u0, D, m, n), 1e-12 * reynolds_power_law(u0, D, m, n));
  // A (eq. 102) converts like a pressure gradient.
  EXPECT_NEAR(u.to_lattice(pressure_gradient_amplitude(rho, u0, nu, D), dim::pressure_gradient),
              pressure_gradient_amplitude(1.0, u_lb, nu_lb, D_lb), 1e-18);
}

TEST(LatticeUnits, BadParametersNameTheParameterAndValue) {
  const auto message = [](auto make) {
    try {
      make();
    } catch (const UnitsError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(
      message([] {
        LatticeUnits::from_tau({D, 80}, nu, rho, 0.5);
      }),
      "relaxation time tau = 0.5 is not allowed: need tau > 0.5 (nu = (tau - 0.5) c_s^2 dt, eq. 11, must be positive)");
  EXPECT_EQ(message([] {
              LatticeUnits::from_tau({D, 80}, -1.2e-6, rho, 1);
            }),
            "viscosity nu = -1.2e-06 m^2/s is not allowed: need a finite value > 0");
  EXPECT_EQ(message([] {
              LatticeUnits::from_tau({D, 0}, nu, rho, 1);
            }),
            "cells per reference length = 0 cells is not allowed: need a finite value > 0");
  EXPECT_EQ(message([] {
              LatticeUnits::from_mach({D, 80}, nu, rho, 0.01, 0);
            }),
            "Mach number = 0 is not allowed: need a finite value > 0");
}

}  // namespace
}  // namespace biofsi::units
