// The on-node reconstructions must give the node exactly the prescribed
// density and velocity, whatever the unknown populations held before.
#include <gtest/gtest.h>

#include <cmath>

#include "boundary/on_node.hpp"

using namespace biofsi;
using namespace biofsi::boundary;
using lattice::Q;

namespace {
lattice::Populations node_state(const lattice::Vec3& u, double rho) {
  auto f = lattice::equilibrium(rho, u);
  for (int i = 0; i < Q; ++i) f[i] *= 1.0 + 0.02 * std::sin(1.0 + 7.0 * i);  // non-equilibrium
  return f;
}
void garble_unknowns(lattice::Populations& f, Face face) {
  for (int i = 0; i < Q; ++i)
    if (normal_component(face, i) > 0) f[i] = 123.0;
}
}  // namespace

TEST(ZouHe, VelocityNodeHasThePrescribedVelocityAndConservesMass) {
  const lattice::Vec3 u{0.03, -0.01, 0.02};
  for (Face face : all_faces) {
    auto f = node_state({0.02, 0.01, -0.01}, 1.01);
    garble_unknowns(f, face);
    const double rho = zou_he_velocity(f, face, u);
    EXPECT_NEAR(lattice::density(f), rho, 1e-14) << to_string(face);
    const auto j = lattice::momentum(f);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(j[a], rho * u[a], 1e-14) << to_string(face) << a;
  }
}

TEST(ZouHe, PressureNodeHasThePrescribedDensityAndNoTangentialVelocity) {
  for (Face face : all_faces) {
    auto f = node_state({0.02, 0.01, -0.01}, 1.0);
    garble_unknowns(f, face);
    const double un = zou_he_pressure(f, face, 1.005);
    EXPECT_NEAR(lattice::density(f), 1.005, 1e-14);
    const auto j = lattice::momentum(f);
    const auto n = inward_normal(face);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(j[a], 1.005 * un * n[a], 1e-14) << to_string(face);
  }
}

TEST(Neem, NodeTakesTheWallVelocityAndTheNeighbourDensity) {
  const auto neighbour = node_state({0.01, 0.02, 0.0}, 0.99);
  lattice::Populations f{};
  const lattice::Vec3 uw{0.05, 0, 0};
  neem_velocity(f, neighbour, uw);
  const double rho = lattice::density(neighbour);
  EXPECT_NEAR(lattice::density(f), rho, 1e-14);
  const auto j = lattice::momentum(f);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(j[a], rho * uw[a], 1e-14);
}

TEST(Outflow, RebuildsOnlyTheUnknownPopulations) {
  const auto inner1 = node_state({0.02, 0, 0}, 1.0), inner2 = node_state({0.01, 0, 0}, 1.0);
  for (Face face : all_faces) {
    auto f = node_state({0, 0, 0}, 1.0);
    const auto before = f;
    outflow_extrapolation(f, face, inner1, inner2);
    for (int i = 0; i < Q; ++i) {
      const bool unknown = normal_component(face, i) > 0;
      EXPECT_DOUBLE_EQ(f[i], unknown ? 2 * inner1[i] - inner2[i] : before[i]);
    }
    outflow_convective(f, face, before, inner1, 0.25);
    for (int i = 0; i < Q; ++i) {
      // Braced: EXPECT_* expands to an if/else, which an unbraced if would capture.
      if (normal_component(face, i) > 0) {
        EXPECT_DOUBLE_EQ(f[i], (before[i] + 0.25 * inner1[i]) / 1.25);
      }
    }
  }
}
