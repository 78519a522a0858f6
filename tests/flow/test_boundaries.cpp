// Each boundary condition against a flow whose solution is known exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "flow/fluid.hpp"

using namespace biofsi;
using boundary::Type;

namespace {

flow::FluidSetup channel(int nz, Type bottom, Type top) {
  flow::FluidSetup s;
  s.extent = {2, 2, nz};
  s.faces[4].type = bottom;
  s.faces[5].type = top;
  return s;
}

void run(flow::Fluid& fluid, int steps) {
  for (int t = 0; t < steps; ++t) fluid.step();
}

}  // namespace

TEST(MovingWall, CouetteProfileIsLinearThroughTheHalfwayWalls) {
  // Bounce-back walls at z = -1/2 and z = nz - 1/2; the top one moves at U
  // (eq. 28). The exact solution u(z) = U (z + 1/2)/nz is linear, which
  // half-way bounce-back reproduces exactly.
  const int nz = 12;
  const double U = 0.02;
  for (auto model : {lbm::Collision::bgk, lbm::Collision::mrt}) {
    auto setup = channel(nz, Type::bounce_back, Type::bounce_back);
    setup.collision = model;
    setup.faces[5].velocity = {U, 0, 0};
    flow::Fluid fluid(setup);
    fluid.initialize_uniform(1.0, {0, 0, 0});
    run(fluid, 6000);
    // Exact up to eq. 28 using rho_w = 1 while the start-up transient leaves
    // the mean density off by ~1e-6 (measured 7e-7 for MRT): tolerance 1e-6 U.
    for (int z = 0; z < nz; ++z) EXPECT_NEAR(fluid.moments(0, 0, z).u[0], U * (z + 0.5) / nz, 1e-6 * U) << z;
  }
}

TEST(Neem, CouetteProfileIsLinearThroughTheWallNodes) {
  // NEEM puts the wall on the boundary nodes (z = 0 and z = nz - 1).
  const int nz = 12;
  const double U = 0.02;
  auto setup = channel(nz, Type::neem_velocity, Type::neem_velocity);
  setup.faces[5].velocity = {U, 0, 0};
  flow::Fluid fluid(setup);
  fluid.initialize_uniform(1.0, {0, 0, 0});
  run(fluid, 8000);
  for (int z = 0; z < nz; ++z) EXPECT_NEAR(fluid.moments(0, 0, z).u[0], U * z / (nz - 1), 1e-6 * U) << z;
}

TEST(Symmetry, HalfChannelWithASymmetryTopEqualsTheFullChannel) {
  // A force-driven channel of height 2H between walls against the lower half
  // H with a symmetry (free-slip) plane on top: the profiles must coincide.
  const int H = 8;
  auto full_setup = channel(2 * H, Type::bounce_back, Type::bounce_back);
  auto half_setup = channel(H, Type::bounce_back, Type::symmetry);
  for (auto* s : {&full_setup, &half_setup}) {
    s->forcing = lbm::Forcing::uniform;
    s->params.force = {1e-6, 0, 0};
    s->collision = lbm::Collision::mrt;
  }
  flow::Fluid full(full_setup), half(half_setup);
  full.initialize_uniform(1.0, {0, 0, 0});
  half.initialize_uniform(1.0, {0, 0, 0});
  for (int t = 0; t < 500; ++t) {
    full.step();
    half.step();
  }
  for (int z = 0; z < H; ++z) EXPECT_NEAR(half.moments(1, 1, z).u[0], full.moments(1, 1, z).u[0], 1e-15) << z;
}

TEST(ZouHe, UniformInflowWithEveryOutflowStaysUniform) {
  // A velocity inlet at xmin and an outflow at xmax, periodic y and z: the
  // exact solution is the uniform inflow velocity everywhere.
  for (Type outflow :
       {Type::outflow_neumann, Type::outflow_extrapolation, Type::outflow_convective, Type::zou_he_pressure}) {
    flow::FluidSetup s;
    s.extent = {16, 2, 2};
    s.faces[0].type = Type::zou_he_velocity;
    s.faces[0].velocity = {0.03, 0, 0};
    s.faces[1].type = outflow;
    flow::Fluid fluid(s);
    fluid.initialize_uniform(1.0, {0.0, 0, 0});
    run(fluid, 12000);  // two reflecting ends: the start-up sound waves decay slowly
    for (int x = 0; x < 16; ++x)
      EXPECT_NEAR(fluid.moments(x, 0, 0).u[0], 0.03, 2e-5) << boundary::to_string(outflow) << " x " << x;
  }
}

TEST(ZouHe, PressureDropDrivesTheExpectedMeanFlux) {
  // Pressure inlet/outlet, walls in z: the mass flux through every plane is
  // the same (steady state, mass conservation across the on-node faces).
  flow::FluidSetup s;
  s.extent = {24, 1, 10};
  s.faces[0] = {Type::zou_he_pressure, {0, 0, 0}, 1.003};
  s.faces[1] = {Type::zou_he_pressure, {0, 0, 0}, 1.0};
  s.faces[4].type = Type::bounce_back;
  s.faces[5].type = Type::bounce_back;
  s.collision = lbm::Collision::mrt;
  s.params.mrt_magic = true;
  flow::Fluid fluid(s);
  fluid.initialize_uniform(1.0, {0, 0, 0});
  run(fluid, 6000);
  // The impulsive start excites the period-2 "staggered" mode of the lattice
  // (alternating in x and in time, it does not decay); the average over two
  // successive steps removes it exactly.
  std::vector<double> flux(24, 0.0);
  for (int k = 0; k < 2; ++k, fluid.step())
    for (int x = 0; x < 24; ++x)
      for (int z = 0; z < 10; ++z) {
        const auto m = fluid.moments(x, 0, z);
        flux[x] += 0.5 * m.rho * m.u[0];
      }
  const double q0 = flux[12];
  EXPECT_GT(q0, 0);
  for (int x = 0; x < 24; ++x) EXPECT_NEAR(flux[x], q0, 1e-4 * q0) << x;
}
