// The collision variants against their definitions: conservation, MRT moment
// equilibria and forcing source from the matrix, MRT == BGK for equal rates
// (the power-law relaxation time: test_power_law_tau.cpp).
#include <gtest/gtest.h>

#include <random>

#include "lbm/collision.hpp"

using namespace biofsi;
using namespace biofsi::lbm;

namespace {
const PowerLawTau newtonian{PowerLaw{}};  // not read by the Newtonian variants

lattice::Populations perturbed_equilibrium(unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> d(-1e-3, 1e-3);
  auto f = lattice::equilibrium(1.02, {0.04, -0.03, 0.02});
  for (auto& v : f) v += d(gen) * 0.05;
  return f;
}
}  // namespace

TEST(Mrt, EquilibriumMomentsAreMTimesTheEquilibrium) {
  // collide_mrt with all rates 1 maps any f to f^eq when there is no force.
  auto f = perturbed_equilibrium(1);
  const auto m = cell_moments<false>(f.data(), nullptr);
  CollisionParams p;
  p.tau = 1.0;
  p.mrt = {1, 1, 1, 1, 1};
  collide_cell<Variant<Collision::mrt, Forcing::none, Viscosity::newtonian>>(f.data(), nullptr, p, newtonian);
  const auto feq = lattice::equilibrium(m.rho, {m.u[0], m.u[1], m.u[2]});
  for (int i = 0; i < Q; ++i) EXPECT_NEAR(f[i], feq[i], 1e-15) << i;
}

TEST(Mrt, ForcingSourceIsMTimesGuoPopulations) {
  // With S = I/tau, MRT's (I - S/2) M Fbar must equal BGK's Guo term: both
  // variants then agree, with and without force, for any tau.
  for (double tau : {0.6, 1.0, 1.7}) {
    auto a = perturbed_equilibrium(2), b = a;
    const double F[3] = {1e-4, -2e-4, 3e-5};
    CollisionParams p;
    const double s = 1.0 / tau;
    p.mrt = {s, s, s, s, s};
    p.tau = tau;
    collide_cell<Variant<Collision::bgk, Forcing::field, Viscosity::newtonian>>(a.data(), F, p, newtonian);
    collide_cell<Variant<Collision::mrt, Forcing::field, Viscosity::newtonian>>(b.data(), F, p, newtonian);
    for (int i = 0; i < Q; ++i) EXPECT_NEAR(a[i], b[i], 1e-15) << "tau " << tau << " i " << i;
  }
}

TEST(Collision, ConservesMassAndAddsTheForceToTheMomentum) {
  const double F[3] = {2e-4, 1e-4, -3e-4};
  for (auto model : biofsi::core::values_of<Collision>()) {
    auto f = perturbed_equilibrium(3);
    const double rho0 = lattice::density(f);
    const auto j0 = lattice::momentum(f);
    CollisionParams p;
    p.tau = 0.8;
    biofsi::core::dispatch(model, [&](auto c) {
      collide_cell<Variant<decltype(c)::value, Forcing::field, Viscosity::newtonian>>(f.data(), F, p, newtonian);
      return 0;
    });
    EXPECT_NEAR(lattice::density(f), rho0, 1e-15);
    const auto j1 = lattice::momentum(f);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(j1[a] - j0[a], F[a], 1e-15);
  }
}
