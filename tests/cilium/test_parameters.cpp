// The chapter-4 set-up in lattice units: the box, the drive and the cilium
// must give back the dimensionless numbers of eq. 100 and Table 4.1.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cilium/parameters.hpp"

using namespace biofsi;

TEST(CiliumParameters, BaselineBoxAndDimensionlessNumbers) {
  cilium::PhysicalParameters p;  // 4.2 baseline: Re_peak 0.2, Wo 0.6, L* 1/4, L_d* 2, W_d* 0.8
  cilium::Resolution r;
  r.cells_per_length = 20;
  r.tau = 1.0;
  const auto s = cilium::lattice_setup(p, r);
  EXPECT_EQ(s.extent.nx, 40);
  EXPECT_EQ(s.extent.ny, 16);
  EXPECT_EQ(s.extent.nz, 40);  // H_d = D/2 = 2L
  const double nu = (r.tau - 0.5) / 3, D = 2.0 * s.extent.nz;
  EXPECT_NEAR(s.peak_velocity * D / nu, 0.2, 1e-12);                             // Re_peak
  EXPECT_NEAR(D * std::sqrt(2 * std::numbers::pi / s.period / nu), 0.6, 1e-12);  // Wo
  EXPECT_NEAR(s.drive_amplitude, 8 * s.peak_velocity * nu / (D * D), 1e-15);     // eq. 102
  EXPECT_NEAR(s.filament.length, 20, 0);
  EXPECT_EQ(s.filament.segments, 20);  // ds = dx
  EXPECT_DOUBLE_EQ(s.h, 1.0);          // radius 0.1 um < dx = 0.3 um: h = dx
}

TEST(CiliumParameters, CiliumInLatticeUnitsKeepsItsDimensionlessGroups) {
  cilium::PhysicalParameters p;
  cilium::Resolution r;
  r.cells_per_length = 30;
  const auto s = cilium::lattice_setup(p, r);
  // k L^2 / K_b and rho_d / (rho_f L^2) are the same in any unit system.
  EXPECT_NEAR(s.filament.spring.k * 30 * 30 / s.filament.bending,
              p.spring_k * p.cilium_length * p.cilium_length / p.bending, 1e-9);
  EXPECT_NEAR(s.filament.excess_linear_density / (30.0 * 30.0),
              p.rho_d() / (p.fluid_density * p.cilium_length * p.cilium_length), 1e-18);
  EXPECT_NEAR(p.rho_d(), 110 * std::numbers::pi * 0.01e-12, 1e-20);  // (rho_c - rho) pi d^2 / 4
}

TEST(CiliumParameters, FineGridUsesTheRadiusAsDeltaWidth) {
  cilium::PhysicalParameters p;
  cilium::Resolution r;
  r.cells_per_length = 90;  // dx = L/90 = 0.067 um < radius 0.1 um
  EXPECT_NEAR(cilium::lattice_setup(p, r).h, 1.5, 1e-12);
}

TEST(CiliumParameters, BadInputNamesTheParameter) {
  cilium::PhysicalParameters p;
  cilium::Resolution r;
  r.cells_per_length = 12;  // W_d = 0.8 L = 9.6 cells: not a whole number
  try {
    cilium::lattice_setup(p, r);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("W_d"), std::string::npos) << e.what();
  }
  p.cilium_length = 13e-6;  // taller than D/2
  r.cells_per_length = 20;
  EXPECT_THROW(cilium::lattice_setup(p, r), std::invalid_argument);
}

TEST(CiliumParameters, PowerLawDriveGivesTheCentreVelocityOfEq115) {
  for (double n : {0.5, 1.0, 1.5}) {
    cilium::PhysicalParameters p;
    p.power_law_index = n;
    p.reynolds_peak = 0.3;
    const double D = p.plate_distance, u0 = p.peak_velocity(), m = p.consistency();
    EXPECT_NEAR(std::pow(u0, 2 - n) * std::pow(D, n) / m, 0.3, 1e-12);  // eq. 114
    const double centre = std::pow(p.drive_amplitude() / (p.fluid_density * m), 1 / n) * n / (n + 1) *
                          std::pow(D / 2, (n + 1) / n);  // eq. 115 at z = D/2
    EXPECT_NEAR(centre / u0, 1.0, 1e-12) << n;
  }
  cilium::PhysicalParameters newtonian;
  newtonian.reynolds_peak = 0.3;
  EXPECT_NEAR(newtonian.consistency(), newtonian.viscosity, 1e-18);
}
