// core/format.hpp writes the digits printf wrote before it (the files are compared byte for
// byte across the move), and its shortest form reads back to the same double.
#include "core/format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace biofsi::core {
namespace {

std::string printf_g(double x, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

// The values where %g is easiest to get wrong: signed zero, the non-finite ones, the
// smallest subnormal, the largest double, the switch to the exponent form, halfway cases.
std::vector<double> awkward_values() {
  return {0.0, -0.0, NAN,   INFINITY, -INFINITY, 5e-324,  1.7976931348623157e308, 1e-5,    1e-4,    999999.5, 1e6,
          0.5, 2.5,  0.125, 9.9995,   -0.1,      1.0 / 3, 123456789012.0,         55851.0, -2.25e-7};
}

// The files' digits must stay those of printf (CSV tables, checkpoints, VTK compared byte for byte).
TEST(Format, SignificantIsPrintfG) {
  std::vector<double> values = awkward_values();
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int k = 0; k < 2000; ++k) values.push_back(mantissa(random) * std::pow(10.0, exponent(random)));
  for (const double x : values)
    for (const int digits : {3, 4, 6, 10, 15, 17}) EXPECT_EQ(significant(x, digits), printf_g(x, digits)) << x;
}

TEST(Format, CsvAndExactDigits) {
  EXPECT_EQ(csv_number(0.1), "0.1");
  EXPECT_EQ(csv_number(1.0 / 3), "0.3333333333");
  EXPECT_EQ(csv_number(NAN), "nan");
  EXPECT_EQ(exact_number(0.1), "0.10000000000000001");
  const double x = 1.0 / 3;
  EXPECT_EQ(std::stod(exact_number(x)), x);
}

TEST(Format, ShortestReadsBackAndKeepsTheExponentForm) {
  EXPECT_EQ(shortest_number(0.5), "0.5");
  EXPECT_EQ(shortest_number(1e-6), "1e-06");
  EXPECT_EQ(shortest_number(1e6), "1e+06");     // fmt's shortest form would write 1000000
  EXPECT_EQ(shortest_number(100000), "1e+05");  // the shorter of the two forms
  EXPECT_EQ(shortest_number(123456), "123456");
  EXPECT_EQ(shortest_number(INFINITY), "inf");
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> value(-1e3, 1e3);
  for (int k = 0; k < 1000; ++k) {
    const double x = value(random);
    EXPECT_EQ(std::stod(shortest_number(x)), x);
  }
}

TEST(Format, ShortNumbers) {
  EXPECT_EQ(short_number(2.4e12), "2.4e12");
  EXPECT_EQ(short_number(3.75e-8), "3.75e-8");
  EXPECT_EQ(short_number(25), "25");
  EXPECT_EQ(short_number(12800), "1.28e4");
  EXPECT_EQ(short_number(1e100), "1e100");
}

}  // namespace
}  // namespace biofsi::core
