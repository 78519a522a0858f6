// Cycle measures of chapter 4 on signals with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "cilium/measures.hpp"

using namespace biofsi;

namespace {
std::vector<double> times(int n) {
  std::vector<double> t(n);
  for (int k = 0; k < n; ++k) t[k] = 3.0 + double(k) / n;  // any whole period
  return t;
}
}  // namespace

TEST(CiliumMeasures, PhaseLagOfAShiftedSine) {
  const auto t = times(100);
  for (double lag : {0.0, 30.0, 95.0, -40.0, 170.0}) {
    std::vector<double> s;
    for (double x : t) s.push_back(0.3 + 2.0 * std::sin(2 * std::numbers::pi * x - lag * std::numbers::pi / 180));
    EXPECT_NEAR(cilium::phase_lag_deg(t, s), lag, 1e-9) << lag;
  }
}

TEST(CiliumMeasures, StrokeAsymmetry) {
  const int n = 64;
  std::vector<double> odd, skewed;
  for (int k = 0; k < n; ++k) {
    const double w = 2 * std::numbers::pi * k / n;
    odd.push_back(std::sin(w) + 0.2 * std::sin(3 * w));     // s(t + T/2) = -s(t)
    skewed.push_back(std::sin(w) + 0.2 * std::cos(2 * w));  // even harmonic breaks it
  }
  EXPECT_NEAR(cilium::stroke_asymmetry(odd), 0.0, 1e-12);
  EXPECT_GT(cilium::stroke_asymmetry(skewed), 0.3);
}

TEST(CiliumMeasures, StretchStateCountsCurvatureDirections) {
  // A filament bent into one arc (state 1), an S (state 2) and a wave (state 3).
  structure::FilamentParameters p;
  p.length = 1.0;
  p.segments = 40;
  p.bending = 1.0;
  p.base = structure::BaseCondition::Hinged;
  auto shape = [&](double (*angle)(double)) {
    structure::Filament::Points x(3, p.segments + 1);
    x.col(0).setZero();
    for (int i = 1; i <= p.segments; ++i) {
      const double s = (i - 0.5) / p.segments, a = angle(s);
      x.col(i) = x.col(i - 1) + (1.0 / p.segments) * Eigen::Vector3d(std::sin(a), 0, std::cos(a));
    }
    return structure::Filament(p, x);
  };
  const auto arc = shape([](double s) { return 0.8 * s; });
  // theta' = kappa ~ cos(pi s): one change of direction; cos(2 pi s): two.
  const auto ess = shape([](double s) { return 0.8 * std::sin(std::numbers::pi * s); });
  const auto wave = shape([](double s) { return 0.8 * std::sin(2 * std::numbers::pi * s); });
  EXPECT_EQ(cilium::sample_cilium(arc, 1.0).stretch_state, 1);
  EXPECT_EQ(cilium::sample_cilium(ess, 1.0).stretch_state, 2);
  EXPECT_EQ(cilium::sample_cilium(wave, 1.0).stretch_state, 3);
  EXPECT_NEAR(cilium::sample_cilium(arc, 1.0).curvature_b, 0.8, 0.01);  // kappa L of the arc
}
