// The four-point delta of eq. 74-75 against the moment conditions it was
// built from (Peskin 2002, sec. 6) and an independent quadrature.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <gsl/gsl_integration.h>

#include "ibm/delta.hpp"

using biofsi::ibm::DeltaKernel;
using biofsi::ibm::phi4;

namespace {

// sum_j g(j - X) over the integers j where the kernel can be non-zero.
template <class G>
double lattice_sum(double X, double reach, G g) {
  double s = 0;
  for (int j = int(std::floor(X - reach)) - 1; j <= int(std::ceil(X + reach)) + 1; ++j) s += g(j - X);
  return s;
}

std::vector<double> random_shifts(int n) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<double> x{0.0, 0.5, 1.0, -0.25};
  for (int i = 0; i < n; ++i) x.push_back(u(gen));
  return x;
}

double integral_of_phi_squared() {
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(200);
  gsl_function f;
  f.function = [](double r, void*) { return phi4(r) * phi4(r); };
  f.params = nullptr;
  double total = 0;
  for (const auto& [a, b] : {std::pair{0.0, 1.0}, std::pair{1.0, 2.0}}) {  // phi is smooth on each
    double value, error;
    gsl_integration_qags(&f, a, b, 1e-14, 1e-13, 200, w, &value, &error);
    total += 2 * value;  // phi is even
  }
  gsl_integration_workspace_free(w);
  return total;
}

}  // namespace

TEST(Phi4, IsContinuousEvenAndSupportedOnTwoCells) {
  EXPECT_NEAR(phi4(1.0 - 1e-12), phi4(1.0 + 1e-12), 1e-9);
  EXPECT_NEAR(phi4(1.0), 0.25, 1e-15);
  EXPECT_NEAR(phi4(0.0), 0.5, 1e-15);
  EXPECT_NEAR(phi4(2.0 - 1e-12), 0.0, 1e-9);
  EXPECT_EQ(phi4(2.0), 0.0);
  EXPECT_EQ(phi4(-2.5), 0.0);
  for (double r : {0.1, 0.7, 1.3, 1.9}) {
    EXPECT_DOUBLE_EQ(phi4(r), phi4(-r));
    EXPECT_GT(phi4(r), 0.0);
  }
}

TEST(Phi4, PartitionOfUnityAndZeroFirstMomentForEveryShift) {
  for (double X : random_shifts(200)) {
    EXPECT_NEAR(lattice_sum(X, 2, phi4), 1.0, 1e-14) << X;
    EXPECT_NEAR(lattice_sum(X, 2, [](double r) { return r * phi4(r); }), 0.0, 1e-14) << X;
  }
}

TEST(Phi4, EvenAndOddNodesCarryHalfEach) {
  for (double X : random_shifts(50)) {
    double even = 0;
    for (int j = -6; j <= 6; j += 2) even += phi4(j - X);
    EXPECT_NEAR(even, 0.5, 1e-14) << X;
  }
}

// sum_j phi(j - X)^2 is the same for every X: then it equals its average over
// X in [0, 1), which is the integral of phi^2 over the line, computed here by
// adaptive quadrature. Both must be Peskin's 3/8.
TEST(Phi4, SumOfSquaresIsConstantAndEqualsTheQuadrature) {
  const double quadrature = integral_of_phi_squared();
  EXPECT_NEAR(quadrature, 3.0 / 8.0, 1e-12);
  for (double X : random_shifts(200))
    EXPECT_NEAR(lattice_sum(X, 2, [](double r) { return phi4(r) * phi4(r); }), quadrature, 1e-13) << X;
}

// h = m dx with integer m: each residue class of the nodes modulo m is a unit
// lattice for phi(./m), so the partition of unity and first moment stay exact.
TEST(DeltaKernel, WiderIntegerKernelsKeepTheMomentConditions) {
  for (double h : {2.0, 3.0}) {
    const DeltaKernel k(h);
    for (double X : random_shifts(50)) {
      EXPECT_NEAR(lattice_sum(X, 2 * h, [&](double d) { return k.weight(d); }), 1.0, 1e-13);
      EXPECT_NEAR(lattice_sum(X, 2 * h, [&](double d) { return d * k.weight(d); }), 0.0, 1e-12);
    }
  }
}

// Poisson summation: sum_j phi((j - X)/m)/m = sum_k phihat(2 pi k m) e^(2 pi i k X/m).
// The unit-lattice conditions (partition of unity, even = odd = 1/2) make phihat
// vanish at every non-zero multiple of pi, so m = 1.5 (2 pi k m = 3 pi k) is still
// exact, while m = 1.25 (2.5 pi k) is not: the sum ripples by about 1.6 %
// (independent Python evaluation: 0.0161 at m = 1.25, 0.0181 at m = 1.3).
TEST(DeltaKernel, HalfIntegerWidthIsExactOtherWidthsRipple) {
  const auto worst_deviation = [](double h) {
    const DeltaKernel k(h);
    double worst = 0;
    for (double X : random_shifts(400))
      worst = std::max(worst, std::abs(lattice_sum(X, 2 * h, [&](double d) { return k.weight(d); }) - 1));
    return worst;
  };
  EXPECT_LT(worst_deviation(1.5), 1e-14);
  EXPECT_NEAR(worst_deviation(1.25), 0.0161, 1e-3);
}

TEST(DeltaKernel, RejectsWidthsBelowOneCell) {
  EXPECT_THROW(DeltaKernel(0.5), std::invalid_argument);
  EXPECT_THROW(DeltaKernel(NAN), std::invalid_argument);
  EXPECT_NO_THROW(DeltaKernel(1.0));
}
