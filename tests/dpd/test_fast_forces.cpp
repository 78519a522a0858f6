// Sub-cycled stiff forces (Simulation::set_fast_forces, impulse r-RESPA): two particles on a
// stiff spring, no pair forces, oscillate at the exact frequency even when the DPD step alone
// would be unstable (omega dt = 3 > 2), and conserve the spring's energy and the momentum.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "dpd/simulation.hpp"

using namespace biofsi::dpd;

namespace {

struct Dimer {
  Simulation sim;
  double k;
};

Simulation dimer(double k, double dt, int substeps, double stretch) {
  Parameters p;
  p.dt = dt;
  p.pairs = InteractionTable(1, 0.0, 0.0);  // no pair forces, no thermostat
  p.kBT = 1.0;
  Particles particles;
  particles.add(Vec3(5.0 - 0.5 * stretch, 5.0, 5.0));
  particles.add(Vec3(5.0 + 0.5 * stretch, 5.0, 5.0));
  Simulation sim(Box(Vec3(10, 10, 10)), p, std::move(particles));
  // A spring of rest length 0 between ids 0 and 1, on the minimum image.
  sim.set_fast_forces({0, 1}, substeps, [k](const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& f) {
    Eigen::Vector3d d = x.col(1) - x.col(0);
    for (int a = 0; a < 3; ++a) d[a] -= 10.0 * std::nearbyint(d[a] / 10.0);
    f.col(0) += k * d;
    f.col(1) -= k * d;
  });
  return sim;
}

double separation(const Simulation& s) {
  const auto& p = s.particles();
  const auto index = p.index_by_id();
  return p.x[index[1]] - p.x[index[0]];
}

}  // namespace

// Largest deviation from a0 cos(omega t) over t in (0, 0.5].
double oscillation_error(int substeps, double& momentum) {
  const double k = 4.5e4, omega = std::sqrt(2.0 * k), dt = 0.01, a0 = 0.1;  // omega dt = 3
  Simulation sim = dimer(k, dt, substeps, a0);
  double worst = 0.0;
  for (int n = 1; n <= 50; ++n) {
    sim.step();
    worst = std::max(worst, std::abs(separation(sim) - a0 * std::cos(omega * n * dt)));
  }
  momentum = std::abs(sim.particles().vx[0] + sim.particles().vx[1]);
  return worst;
}

TEST(FastForces, StiffSpringFollowsTheExactOscillationAtSecondOrder) {
  // Reduced mass 1/2: omega = sqrt(2 k) = 300; the inner velocity Verlet's phase error is
  // omega^3 h^2 t / 24: 5.6e-3 rad at h = 1e-4, t = 0.5, a quarter of it at h / 2.
  double momentum = 0.0;
  const double coarse = oscillation_error(100, momentum), fine = oscillation_error(200, momentum);
  EXPECT_LT(coarse, 0.01 * 0.1);
  EXPECT_NEAR(std::log2(coarse / fine), 2.0, 0.15);
  EXPECT_LT(momentum, 1e-9);
}

TEST(FastForces, WithoutSubstepsTheSameSpringBlowsUp) {
  const double k = 4.5e4, dt = 0.01, a0 = 0.1;
  Simulation sim = dimer(k, dt, 1, a0);
  for (int n = 0; n < 50; ++n) sim.step();
  EXPECT_GT(std::abs(separation(sim)), 10.0 * a0);  // omega dt = 3: velocity Verlet is unstable
}

// Adaptive sub-steps: with the spring's frequency as the hook, the step takes
// ceil(omega dt / phase) sub-steps and follows the exact oscillation as a fixed count would.
TEST(FastForces, AdaptiveSubstepsFollowTheFrequency) {
  const double k = 4.5e4, omega = std::sqrt(2.0 * k), dt = 0.01, a0 = 0.1;  // omega dt = 3
  Simulation sim = dimer(k, dt, 1, a0);
  const auto spring = [k](const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& f) {
    Eigen::Vector3d d = x.col(1) - x.col(0);
    for (int a = 0; a < 3; ++a) d[a] -= 10.0 * std::nearbyint(d[a] / 10.0);
    f.col(0) += k * d;
    f.col(1) -= k * d;
  };
  sim.set_fast_forces({0, 1}, Simulation::AdaptiveSubsteps{1, 1000, 0.03}, spring,
                      [omega](const Eigen::Matrix3Xd&) { return omega; });
  double worst = 0.0;
  for (int n = 1; n <= 50; ++n) {
    sim.step();
    worst = std::max(worst, std::abs(separation(sim) - a0 * std::cos(omega * n * dt)));
  }
  EXPECT_EQ(sim.last_fast_substeps(), 100);  // ceil(3 / 0.03)
  EXPECT_LT(worst, 0.01 * a0);
}

// A step whose fast forces throw std::domain_error is redone from its start with twice
// the sub-steps (here a failure injected at the 3rd force call, inside the first step's
// 4 sub-steps): the step then equals one taken with 8 sub-steps from the start. At the
// maximum the error reaches the caller.
TEST(FastForces, AFailedStepIsRedoneWithMoreSubsteps) {
  const double k = 4.5e4, dt = 0.01, a0 = 0.1;
  const auto failing_spring = [k](int& calls) {
    return [k, &calls](const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& f) {
      if (++calls == 3) throw std::domain_error("injected failure");
      Eigen::Vector3d d = x.col(1) - x.col(0);
      for (int a = 0; a < 3; ++a) d[a] -= 10.0 * std::nearbyint(d[a] / 10.0);
      f.col(0) += k * d;
      f.col(1) -= k * d;
    };
  };
  int calls = 0;
  Simulation sim = dimer(k, dt, 1, a0);
  sim.set_fast_forces({0, 1}, Simulation::AdaptiveSubsteps{4, 64, 0.1}, failing_spring(calls), {});
  sim.step();
  EXPECT_EQ(sim.last_fast_substeps(), 8);
  Simulation reference = dimer(k, dt, 8, a0);
  reference.step();
  EXPECT_NEAR(separation(sim), separation(reference), 1e-15);
  EXPECT_NEAR(sim.particles().vx[0], reference.particles().vx[0], 1e-12);
  int capped_calls = 0;
  Simulation capped = dimer(k, dt, 1, a0);
  capped.set_fast_forces({0, 1}, Simulation::AdaptiveSubsteps{4, 4, 0.1}, failing_spring(capped_calls), {});
  EXPECT_THROW(capped.step(), std::domain_error);
}
