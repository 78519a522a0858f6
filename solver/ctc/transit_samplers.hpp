#pragma once
// What a transit measures (ctc/transit.hpp): after every step the membrane sub-steps and the
// bond number (the time average, the histogram, the formation sites), and at every sample
// the cell (centre, velocity, shape, leaks, wall contact) with the extremes the summary quotes.
#include <iosfwd>
#include <map>
#include <vector>

#include "ctc/system.hpp"
#include "ctc/transit.hpp"

namespace biofsi::ctc {

// One sample of the cell.
struct CellSample {
  CellState cell;
  double axis_offset = 0;  // distance of the centre from the centreline
  int bonds = 0;
  std::vector<CtcSystem::Leak> leaked;      // particles on the wrong side of the membrane
  CtcSystem::WallContact contact;           // membrane within d_on of the wall (where bonds can form)
  int interval_substeps = 0;                // the most membrane sub-steps a step took since the last sample
  double area_ratio = 0, volume_ratio = 0;  // A / A0, V / V0
};

// The cell's state now (CtcSystem::cell_state). Its centre's x and z differ at round-off with
// the alignment of the CellState it is returned into (Eigen computes two of the three row means
// as one packet, which two depending on the destination's address mod 16), so every sample
// reads it into the same 16-byte-aligned place: the digits of series.csv then do not depend on
// where the caller keeps it.
CellState cell_state_now(const CtcSystem& system);

class TransitSampler {
public:
  // The cell's state now is the reference of the area and volume ratios.
  explicit TransitSampler(const CtcSystem& system);
  const CellState& initial() const { return initial_; }

  // After every step.
  void count_step();
  // The cell in `c` (the system's state now); updates the extremes.
  CellSample sample(const CellState& c);

  // Fraction of the steps with each bond number.
  const std::map<int, long>& steps_with_bonds() const { return steps_with_; }
  // Everything the sampler measured into the summary (after the last step).
  void summarise(TransitSummary& out) const;

private:
  friend void save_state(std::ostream& out, const TransitSampler& sampler);  // transit_state.hpp
  friend void load_state(std::istream& in, TransitSampler& sampler);
  const CtcSystem& system_;
  CellState initial_;
  std::map<int, long> steps_with_;  // bond number -> steps
  std::vector<double> formation_arclengths_;
  double bond_steps_ = 0, substep_sum_ = 0;
  int interval_substeps_ = 0, max_bonds_ = 0;
  // The extremes over the samples.
  double max_area_expansion_ = 0, min_volume_ratio_ = 1, max_height_ = 0, max_axis_offset_ = 0, max_contact_area_ = 0;
  int max_leaks_ = 0;
};

}  // namespace biofsi::ctc
