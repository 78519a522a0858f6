#pragma once
// What a run costs before it runs, and the checks that stop a run that would
// be unstable or not fit: each throws UnitsError with the numbers.
#include <array>
#include <optional>

#include "units/lattice_units.hpp"

namespace biofsi::units {

struct CostEstimate {
  std::array<long, 3> cells{};  // nx, ny, nz
  double cell_count = 0;        // nx ny nz
  double steps = 0;
  double cell_updates = 0;  // cell_count * steps
  double bytes_per_cell = 0;
  double bytes = 0;  // cell_count * bytes_per_cell
};
CostEstimate estimate_cost(std::array<long, 3> cells, double steps, double bytes_per_cell);

// sysconf(_SC_PHYS_PAGES) * sysconf(_SC_PAGE_SIZE).
double physical_memory_bytes();
// What a new run may take: MemAvailable of /proc/meminfo (free memory plus what the kernel can
// reclaim), else MemTotal, else physical_memory_bytes() where /proc is not there.
double available_memory_bytes();

// tau must exceed tau_min (> 0.5: near 0.5 BGK is unstable).
void check_tau(double tau, double tau_min = 0.5 + 1e-3);
// Ma = u_lattice / c_s of an SI velocity must not exceed mach_max
// (compressibility errors grow like Ma^2).
void check_mach(const LatticeUnits& units, double velocity, double mach_max = 0.1);
// The domain must fit in memory_budget bytes (default: physical memory), e.g.
// "domain 2000x2000x2000 cells needs 2.4e12 bytes, more than the 2.5e10 bytes of memory".
void check_memory(const CostEstimate& cost, std::optional<double> memory_budget = std::nullopt);

}  // namespace biofsi::units
