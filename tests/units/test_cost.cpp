// Cost estimate and the checks that refuse unstable or oversized runs.
#include <gtest/gtest.h>

#include <fstream>

#include "units/cost.hpp"
#include "units/describe.hpp"

namespace biofsi::units {
namespace {

template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const UnitsError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Cost, CellsStepsAndBytes) {
  const CostEstimate c = estimate_cost({80, 16, 40}, 2.5e5, 344);
  EXPECT_EQ(c.cell_count, 51200);
  EXPECT_EQ(c.cell_updates, 51200 * 2.5e5);
  EXPECT_EQ(c.bytes, 51200.0 * 344);
  EXPECT_NE(error_of([] { estimate_cost({0, 1, 1}, 1, 8); }), "(no error)");
}

TEST(Cost, MemoryCheckMessage) {
  const CostEstimate c = estimate_cost({2000, 2000, 2000}, 1, 300);
  EXPECT_EQ(c.bytes, 2.4e12);
  EXPECT_EQ(error_of([&] { check_memory(c, 2.5e10); }),
            "domain 2000x2000x2000 cells needs 2.4e12 bytes, more than the 2.5e10 bytes of the memory budget");
  // Against this machine's memory (2.4 TB is more than any test machine has).
  EXPECT_NE(error_of([&] { check_memory(c); }).find("bytes of memory"), std::string::npos);
  EXPECT_EQ(error_of([] { check_memory(estimate_cost({64, 64, 64}, 1, 344)); }), "(no error)");
}

TEST(Cost, PhysicalMemoryMatchesProcMeminfo) {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kib = 0;
  while (meminfo >> key && key != "MemTotal:") meminfo.ignore(1 << 10, '\n');
  meminfo >> kib;
  ASSERT_GT(kib, 0) << "MemTotal not found in /proc/meminfo";
  EXPECT_NEAR(physical_memory_bytes(), kib * 1024, 0.01 * kib * 1024);
}

TEST(Cost, TauAndMachChecks) {
  EXPECT_EQ(error_of([] { check_tau(0.5005); }),
            "relaxation time tau = 0.5005 is too small: allowed (0.501, inf); lattice viscosity (tau - 0.5)/3 = "
            "0.000167 (eq. 11)");
  EXPECT_EQ(error_of([] { check_tau(0.51); }), "(no error)");
  EXPECT_NE(error_of([] { check_tau(0.51, 0.55); }), "(no error)");
  // Baseline units (dx = 0.3 um, tau = 2): 1 m/s is 0.125 lattice units, Ma = 0.2165.
  const LatticeUnits u = LatticeUnits::from_tau({24e-6, 80}, 1.2e-6, 1000, 2.0);
  EXPECT_EQ(error_of([&] { check_mach(u, 0.01); }), "(no error)");
  EXPECT_EQ(error_of([&] { check_mach(u, 1.0); }),
            "Mach number u/c_s = 0.217 exceeds the bound 0.1 (u = 1 m/s = 0.125 lattice units, dx = 3e-7 m, "
            "dt = 3.75e-8 s): lower dt (a smaller tau) or refine dx");
  EXPECT_EQ(error_of([&] { check_mach(u, 1.0, 0.3); }), "(no error)");
}

TEST(Describe, AlignedLinesWithTheBaselineNumbers) {
  const LatticeUnits u = LatticeUnits::from_tau({24e-6, 80}, 1.2e-6, 1000, 2.0);
  FlowDescription flow{24e-6, 0.01, 119.366207, std::nullopt, std::nullopt, {80, 16, 40}, 2.234e5, 344};
  const std::string text = describe(u, flow);
  for (const std::string expected :
       {"Re = u0 D / nu", "0.2\n", "Wo = D sqrt(2 pi f / nu)", "0.6\n", "3.75e-08 s", "2.234e+05 steps", "0.00125\n",
        "0.002165\n", "80 x 16 x 40 = 5.12e4", "1.76e7 bytes (344 bytes/cell)", "1.14e10\n", "1.667e+05 Pa/m"})
    EXPECT_NE(text.find(expected), std::string::npos) << expected << " in\n" << text;
  // Aligned: the SI column starts at the same place on every line.
  const auto si_column = text.find("SI");
  std::size_t start = 0;
  for (auto end = text.find('\n'); end != std::string::npos; start = end + 1, end = text.find('\n', start)) {
    const std::string line = text.substr(start, end - start);
    ASSERT_GT(line.size(), si_column) << line;
    EXPECT_EQ(line[si_column - 1], ' ') << line;
  }
  flow.power_law_n = 0.5, flow.consistency = 1e-5;
  EXPECT_NE(describe(u, flow).find("Re_PL = u0^(2-n) D^n / m"), std::string::npos);
}

}  // namespace
}  // namespace biofsi::units
