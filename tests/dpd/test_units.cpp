// Table 6.1 of the thesis: the "Simulation input" column from the "Physical value" column,
// within the rounding of the table; and the Fan et al. viscosity of the thesis fluid.
#include <gtest/gtest.h>

#include <cmath>

#include "dpd/units.hpp"
#include "dpd/viscosity.hpp"

using namespace biofsi::dpd;

namespace {

struct Row {
  const char* name;
  double physical;
  Dimension dimension;
  double simulation;  // as printed
};

// Relative rounding of a printed number with `digits` significant digits.
double printed_tolerance(double value, int digits) {
  return 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(value))) - digits + 1) / std::abs(value);
}

const Row kTable61[] = {
    {"CTC diameter", 9e-6, dimension::length, 9},
    {"vessel diameter", 14e-6, dimension::length, 14},
    {"R1", 28e-6, dimension::length, 28},
    {"R2", 42e-6, dimension::length, 42},
    {"H0", 7e-6, dimension::length, 7},
    {"plasma viscosity", 1.2e-3, dimension::viscosity, 1.43},
    {"kBT", 4.28e-21, dimension::energy, 1},
    {"driven force density", 1.284e5, dimension::force_density, 30},
    {"bending modulus", 3.6e-18, dimension::energy, 841.12},
    {"global area constant", 3.35e-3, dimension::tension, 7.83e5},
    {"local area constant", 5.2e-6, dimension::tension, 1.21e3},
    {"volume constant", 3.35e-3, dimension::tension, 7.83e5},
    {"k_on", 1e4, dimension::rate, 1960},
    {"k_off", 20, dimension::rate, 3.92},
    {"sigma_on", 5e-7, dimension::tension, 116.82},
    {"sigma_off", 5e-8, dimension::tension, 11.68},
    {"d_on", 0.1e-6, dimension::length, 0.1},
    {"d_off", 0.1e-6, dimension::length, 0.1},
    {"K_s", 2e-3, dimension::tension, 4.67e5},
    {"l_b0", 0.025e-6, dimension::length, 0.025},
    {"receptor density", 4.63e12, dimension::per_area, 4.63},
    {"ligand density", 1.73e12, dimension::per_area, 1.73},
    {"time step", 4.9e-5, dimension::time, 2.5e-4},
    {"cut-off radius", 1e-6, dimension::length, 1.0},
};

int significant_digits(double printed) {
  // Digits as printed in Table 6.1 (841.12 -> 5, 7.83e5 -> 3, 1960 -> 3, 9 -> 1, ...).
  for (int d = 1; d <= 6; ++d) {
    const double scale = std::pow(10.0, std::floor(std::log10(printed)) - d + 1);
    if (std::abs(std::round(printed / scale) * scale - printed) < 1e-9 * printed) return d;
  }
  return 6;
}

}  // namespace

TEST(DpdUnits, ReproducesTable61) {
  const DpdUnits units = DpdUnits::table_6_1();
  for (const Row& row : kTable61) {
    const double got = units.to_dpd(row.physical, row.dimension);
    // Within half a unit of the last printed digit (1.2e-3 / 8.389e-4 = 1.4305 -> 1.43,
    // 5.2e-6 / 4.28e-9 = 1214.95 -> 1.21e3). The time-step row defines C_t, so it checks
    // only the round trip; k_on, k_off and the viscosity test C_t independently.
    const double tol = printed_tolerance(row.simulation, significant_digits(row.simulation));
    EXPECT_NEAR(got / row.simulation, 1.0, tol) << row.name << ": got " << got;
    EXPECT_NEAR(units.to_si(got, row.dimension), row.physical, 1e-12 * row.physical);
  }
  EXPECT_NEAR(units.time(), 0.196, 1e-12);
}

TEST(DpdUnits, PrintedViscosityScaleIsInconsistentWithTheTable) {
  // C_mu = 5.1e-5 Pa s as printed: the viscosity row would read 23.5 instead of 1.43 and
  // the time step 4.1e-3 instead of 2.5e-4 (INTERPRETATIONS.md: DPD: Table 6.1 viscosity scale;
  // see units.hpp).
  const DpdUnits printed(1e-6, DpdUnits::printed_table_6_1_viscosity_scale, 4.28e-21);
  EXPECT_NEAR(printed.to_dpd(1.2e-3, dimension::viscosity), 23.53, 0.01);
  EXPECT_NEAR(printed.to_dpd(4.9e-5, dimension::time), 4.12e-3, 1e-5);
  // The energy and length rows do not involve C_mu and agree either way.
  EXPECT_NEAR(printed.to_dpd(3.6e-18, dimension::energy), 841.12, 0.01);
}

TEST(DpdUnits, RejectsNonPositiveScales) {
  EXPECT_THROW(DpdUnits(0, 1, 1), std::invalid_argument);
  EXPECT_THROW(DpdUnits(1, -1, 1), std::invalid_argument);
}

TEST(DpdViscosity, FanFormulaGivesTheThesisPlasmaViscosity) {
  // s = 1/2, n = 3, gamma = 4.5, kBT = 1, r_c = 1: by hand, 3 * 13.125 / (16 pi 4.5)
  // + 16 pi 4.5 * 9 / (5 * 13.125 * 4.5 * 5.5) = 0.174076 + 1.253373 = 1.427449.
  EXPECT_NEAR(fan_viscosity(0.5, 4.5, 3.0, 1.0, 1.0), 1.427449, 1e-6);
  EXPECT_NEAR(fan_viscosity(0.5, 4.5, 3.0, 1.0, 1.0), 1.43, 0.005);  // Table 6.1
}

TEST(DpdViscosity, FanFormulaReducesToGrootWarrenForS2) {
  // Groot & Warren (1997): eta = 45 kBT / (4 pi gamma r_c^3) + 2 pi gamma n^2 r_c^5 / 1575.
  for (double gamma : {3.0, 4.5, 9.0}) {
    const double gw = 45.0 / (4 * M_PI * gamma) + 2 * M_PI * gamma * 9.0 / 1575.0;
    EXPECT_NEAR(fan_viscosity(2.0, gamma, 3.0, 1.0, 1.0), gw, 1e-12);
  }
}
