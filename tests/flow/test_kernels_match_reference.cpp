// Every compiled stream-collide variant (AA pattern, link boundaries)
// reproduces the plain two-lattice reference to round-off.
#include <gtest/gtest.h>

#include <cmath>

#include "flow/fluid.hpp"
#include "reference_kernel.hpp"

using namespace biofsi;
using lattice::Q;
using lbm::Collision;
using lbm::Forcing;
using lbm::Viscosity;

namespace {

struct Case {
  Collision collision;
  Forcing forcing;
  Viscosity viscosity;
  bool walls;
  bool magic;  // MRT odd rates from Lambda = 3/16 (the default of every cilium run)
};

std::string name(const Case& k) {
  return lbm::to_string(k.collision) + "_" + lbm::to_string(k.forcing) + "_" + lbm::to_string(k.viscosity) +
         (k.walls ? "_walls" : "_periodic") + (k.magic ? "_magic" : "");
}

double max_difference_after(const Case& k, int steps) {
  const int nx = 15, ny = 6, nz = 5;  // rows of 15 = packs of 8, 4, 2 and 1 (flow/fluid.cpp update_row)
  flow::FluidSetup setup;
  setup.extent = {nx, ny, nz};
  setup.collision = k.collision;
  setup.forcing = k.forcing;
  setup.viscosity = k.viscosity;
  setup.params.tau = 0.83;
  setup.params.mrt_magic = k.magic;
  setup.params.power_law = {0.04, k.viscosity == Viscosity::power_law ? 0.6 : 1.0, 0.52, 3.0};
  setup.params.force = {2e-5, -1e-5, 3e-6};
  if (k.walls) {
    setup.faces[4].type = boundary::Type::bounce_back;
    setup.faces[5].type = boundary::Type::bounce_back;
  }
  flow::Fluid fluid(setup);
  reference::ReferenceFluid ref{nx,
                                ny,
                                nz,
                                k.walls,
                                k.collision,
                                k.forcing,
                                k.viscosity,
                                setup.params,
                                std::vector<double>(nx * ny * nz * Q),
                                std::vector<double>(nx * ny * nz * 3)};
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const double rho = 1 + 0.01 * std::sin(x + 2.0 * y);
        const lattice::Vec3 u{0.02 * std::cos(0.7 * y + z), 0.01 * std::sin(0.4 * x), 0.015 * std::cos(x + z)};
        auto f = lattice::equilibrium(rho, u);
        for (int i = 0; i < Q; ++i) f[i] *= 1 + 1e-3 * std::sin(3.0 * i + x - y + 2 * z);
        fluid.set_populations(x, y, z, f);
        const long n = ref.cell(x, y, z);
        std::copy(f.begin(), f.end(), ref.f.begin() + n * Q);
        const double F[3] = {1e-5 * std::sin(x), 2e-5 * std::cos(y + z), -1e-5};
        for (int a = 0; a < 3; ++a) {
          ref.force[3 * n + a] = F[a];
          if (k.forcing == Forcing::field) fluid.force_field(a)[std::size_t(fluid.storage().index(x, y, z))] = F[a];
        }
      }
  double worst = 0;
  for (int s = 0; s < steps; ++s) {
    fluid.step();
    ref.step();
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {
          const auto f = fluid.populations(x, y, z);
          for (int i = 0; i < Q; ++i) worst = std::max(worst, std::abs(f[i] - ref.f[ref.cell(x, y, z) * Q + i]));
        }
  }
  return worst;
}

}  // namespace

TEST(Kernels, EveryVariantMatchesTheReferenceToRoundOff) {
  for (auto col : biofsi::core::values_of<Collision>())
    for (auto frc : biofsi::core::values_of<Forcing>())
      for (auto vis : biofsi::core::values_of<Viscosity>())
        for (bool walls : {false, true})
          for (bool magic : {false, true}) {
            if (magic && col != Collision::mrt) continue;  // mrt_magic sets MRT rates only
            const Case k{col, frc, vis, walls, magic};
            EXPECT_LT(max_difference_after(k, 9), 1e-13) << name(k);
          }
}
