// The pair force against eq. 78-81 written out independently, and the kernel (through the
// Simulation) against the same formulas for a single pair, across a periodic boundary.
#include <gtest/gtest.h>

#include <cmath>

#include "core/pair_random.hpp"
#include "dpd/pair_force.hpp"
#include "dpd/simulation.hpp"

using namespace biofsi::dpd;

namespace {

// F_ij . r_hat for eq. 78-81 with w_D = (1 - r/rc)^s, w_R = sqrt(w_D).
double reference_force(double r, double rv, double xi, double a, double gamma, double kBT, double dt, double s,
                       double rc) {
  if (r >= rc) return 0.0;
  const double wd = std::pow(1.0 - r / rc, s);
  return a * (1.0 - r / rc) - gamma * wd * rv + std::sqrt(2.0 * gamma * kBT) * std::sqrt(wd) * xi / std::sqrt(dt);
}

}  // namespace

TEST(DpdPairForce, MatchesFormulasForEachWeight) {
  const double a = 25, gamma = 4.5, kBT = 1, dt = 0.01, rc = 1.0;
  const PairCoefficients c{a, gamma, std::sqrt(2 * gamma * kBT / dt)};
  for (double r : {0.05, 0.3, 0.5, 0.77, 0.99}) {
    const double q = 1 - r / rc, rv = -0.7, xi = 1.3;
    EXPECT_NEAR(pair_force_magnitude(q, rv, xi, c, WeightHalf{}),
                reference_force(r, rv, xi, a, gamma, kBT, dt, 0.5, rc), 1e-12);
    EXPECT_NEAR(pair_force_magnitude(q, rv, xi, c, WeightGrootWarren{}),
                reference_force(r, rv, xi, a, gamma, kBT, dt, 2.0, rc), 1e-12);
    EXPECT_NEAR(pair_force_magnitude(q, rv, xi, c, WeightGeneral{0.5 * 1.3}),
                reference_force(r, rv, xi, a, gamma, kBT, dt, 1.3, rc), 1e-12);
  }
  // Conservative part alone at half the cut-off: a/2 (eq. 78 with r/r_c; INTERPRETATIONS.md:
  // DPD: conservative force).
  EXPECT_DOUBLE_EQ(pair_force_magnitude(0.5, 0.0, 0.0, c, WeightHalf{}), 12.5);
}

TEST(DpdPairForce, KernelGivesTheFormulaForOnePairAcrossThePeriodicBoundary) {
  for (double s : {0.5, 2.0, 1.0}) {
    Parameters p;
    p.weight_exponent = s;
    p.cutoff = 1.2;
    const Box box(Vec3(5, 6, 7));
    Particles two;
    two.add(Vec3(0.1, 3.0, 3.5), Vec3(0.3, -0.2, 0.1));
    two.add(Vec3(4.6, 3.2, 3.1), Vec3(-0.5, 0.4, 0.2));  // 0.5 away through x = 0
    Simulation sim(box, p, two);
    sim.compute_forces();
    const Vec3 rij = box.minimum_image(two.position(0) - two.position(1));
    const double r = rij.norm();
    const double rv = rij.dot(two.velocity(0) - two.velocity(1)) / r;
    const double xi = biofsi::core::pair_random(0, 1, biofsi::core::step_key(p.seed, 0));
    const Vec3 expected = reference_force(r, rv, xi, 25, 4.5, 1, p.dt, s, p.cutoff) * rij / r;
    const auto index = sim.particles().index_by_id();  // the Simulation may reorder
    EXPECT_NEAR((sim.particles().force(index[0]) - expected).norm(), 0.0, 1e-12) << "s = " << s;
    EXPECT_NEAR((sim.particles().force(index[1]) + expected).norm(), 0.0, 1e-12) << "s = " << s;
  }
}

TEST(DpdPairForce, NothingBeyondTheCutoff) {
  Parameters p;
  const Box box(Vec3(5, 5, 5));
  Particles two;
  two.add(Vec3(1, 1, 1), Vec3(1, 0, 0));
  two.add(Vec3(2.0001, 1, 1), Vec3(-1, 0, 0));
  Simulation sim(box, p, two);
  sim.compute_forces();
  EXPECT_EQ(sim.particles().force(0).norm(), 0.0);
  EXPECT_EQ(sim.particles().force(1).norm(), 0.0);
}
