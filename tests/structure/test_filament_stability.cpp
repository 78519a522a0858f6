// The explicit stability limit of SSP-RK3 on the filament, its estimate
// Filament::critical_time_step() and the sub-cycling of advance().
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "structure/filament.hpp"

using namespace biofsi::structure;

namespace {

struct Regime {
  const char* name;
  BaseCondition base;
  double bending, stretching, spring_k;
  SpringAngle angle = SpringAngle::FirstSegment;
};

// Bending-, tension- and spring-dominated cases (the estimate sums the three parts, so a
// dominated case is where it must be tight).
const Regime regimes[] = {
    {"bending/hinged", BaseCondition::Hinged, 1.0, 0.03, 0.0},
    {"bending/clamped", BaseCondition::Clamped, 1.0, 0.03, 0.0},
    {"bending/spring", BaseCondition::RotationalSpring, 1.0, 0.03, 2.0},
    {"tension/hinged", BaseCondition::Hinged, 0.0, 1e4, 0.0},
    {"spring-dominated", BaseCondition::RotationalSpring, 1e-2, 0.03, 100.0},
    // The AtWall ghost is bounded by the clamped one: the bending limit applies.
    {"stiff spring/at-wall", BaseCondition::RotationalSpring, 1e-2, 0.03, 100.0, SpringAngle::AtWall},
};

FilamentParameters parameters(const Regime& r, int segments) {
  FilamentParameters p;
  p.segments = segments;
  p.base = r.base;
  p.bending = r.bending;
  p.stretching = r.stretching;
  p.spring = BasalSpring{r.spring_k, 0.0, SpringUnits::MomentPerRadian};
  p.spring_angle = r.angle;
  return p;
}

// Straight filament with 1e-6 L of random noise (every mode excited) advanced `steps`
// steps at dt = ratio * critical_time_step(). Stable: no exception and no growth.
bool runs_stably(const FilamentParameters& p, double ratio, int steps = 3000) {
  Filament f(p);
  const Filament::Points straight = f.positions();
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 1e-6 * p.length);
  Filament::Points x = straight;
  for (Eigen::Index i = 1; i < x.cols(); ++i)
    for (int c = 0; c < 3; ++c) x(c, i) += noise(rng);
  f.set_state(x, Filament::Points::Zero(3, x.cols()));
  const double dt = ratio * f.critical_time_step();
  try {
    for (int k = 0; k < steps; ++k) f.step(dt);
  } catch (const FilamentUnstable&) {
    return false;
  }
  return (f.positions() - straight).cwiseAbs().maxCoeff() < 1e-4 * p.length;
}

// Bisection for the largest stable ratio dt / critical_time_step().
double measured_limit_ratio(const FilamentParameters& p) {
  double stable = 0.5, unstable = 2.0;
  for (int it = 0; it < 10; ++it) {
    const double mid = 0.5 * (stable + unstable);
    (runs_stably(p, mid) ? stable : unstable) = mid;
  }
  return stable;
}

}  // namespace

TEST(FilamentStability, StableBelowEstimateUnstableWellAbove) {
  for (const auto& r : regimes) {
    for (int segments : {12, 40}) {
      const auto p = parameters(r, segments);
      EXPECT_TRUE(runs_stably(p, 0.9)) << r.name << " N_b = " << segments;
      EXPECT_FALSE(runs_stably(p, 1.5)) << r.name << " N_b = " << segments;
    }
  }
}

// The measured RK3 limit: dt_crit = C ds^2 sqrt(rho_d/K_b) with C = sqrt(3)/4 = 0.433 for
// bending and dt_crit = C ds sqrt(rho_d/K_s) with C = sqrt(3)/2 = 0.866 for tension (and the
// spring term k/ds^3): measured limits are 1.00-1.05 times the estimate for N_b >= 8
// (1.09 when the spring dominates, where the estimate is slightly pessimistic).
TEST(FilamentStability, EstimateMatchesMeasuredLimit) {
  for (const auto& r : regimes) {
    const auto p = parameters(r, 24);
    const double ratio = measured_limit_ratio(p);
    EXPECT_GE(ratio, 1.0) << r.name;
    EXPECT_LE(ratio, 1.12) << r.name;
  }
  // The constants themselves, on the bending- and tension-dominated cases.
  const Filament bending(parameters(regimes[0], 24)), tension(parameters(regimes[3], 24));
  const double ds = 1.0 / 24;
  EXPECT_NEAR(bending.critical_time_step() / (ds * ds), std::sqrt(3.0) / 4.0, 0.01);
  EXPECT_NEAR(tension.critical_time_step() / (ds / std::sqrt(1e4)), std::sqrt(3.0) / 2.0, 1e-9);
}

TEST(FilamentStability, NonFiniteStepNamesTheParameters) {
  Filament f(parameters(regimes[0], 16));
  Filament::Points x = f.positions();
  x(0, 8) += 1e-3;
  f.set_state(x, Filament::Points::Zero(3, x.cols()));
  try {
    for (int k = 0; k < 100000; ++k) f.step(3.0 * f.critical_time_step());
    FAIL() << "expected FilamentUnstable";
  } catch (const FilamentUnstable& e) {
    const std::string what = e.what();
    for (const char* name : {"K_s", "K_b", "rho_d", "dt"})
      EXPECT_NE(what.find(name), std::string::npos) << name << " missing in: " << what;
  }
}

TEST(FilamentStability, AdvanceSubCyclesWithCeilOfTheRatio) {
  auto p = parameters(regimes[0], 16);
  Filament f(p);
  const double dt_fluid = 0.05;
  const double expected = std::ceil(dt_fluid / f.stable_time_step());
  EXPECT_EQ(f.advance(dt_fluid), static_cast<std::int64_t>(expected));
  EXPECT_NEAR(f.time(), dt_fluid, 1e-15);
  EXPECT_EQ(f.advance(1e-9), 1);  // below the limit: one step
}

TEST(FilamentStability, NeutralBuoyancyNeedsTheCoupling) {
  auto p = parameters(regimes[0], 16);
  p.excess_linear_density = 0.0;
  Filament f(p);
  EXPECT_THROW(f.step(1e-4), std::logic_error);
  EXPECT_THROW(f.advance(1e-2), std::logic_error);
  Filament::Points force;
  f.elastic_force_density(force);  // still available to an IB coupling
  EXPECT_EQ(force.cols(), 17);
  EXPECT_EQ(force.cwiseAbs().maxCoeff(), 0.0);  // straight and unstretched
}
