#pragma once
// The instability watchdogs of a transit: checks of what the run relies on, made while it runs,
// that stop it the moment one breaks instead of letting it finish with nonsense. Each throws
// std::runtime_error naming the step, the time, the place, the quantity and the parameter to
// change (`biofsi ctc` then records "unstable: ..." in run.json and exits 3). The bounds:
//  * the fastest mobile particle moves at most max_step_travel = 0.5 r_c per step (checked
//    after every step): the pre-flight (app/ctc_checks.cpp) admits a flow of 0.1 r_c per step;
//    thermal speeds add a few units (kBT = m = 1) and the impacts of chapter 6 a few tens, so
//    five times the flow's bound is only passed when the forces have blown up;
//  * no leaks (checked at every sample, where the sampler counts them): plasma inside the
//    membrane or cytoplasm outside it. The membrane bounce-back is a continuous collision of
//    each path with the moving triangles (membrane_sweep.hpp), which cannot miss a crossing:
//    0 leaks at rest and in the hardest archived wall impact (tests/ctc/test_impact.cpp), so
//    one leak already means the membrane itself broke (a folded or inverted triangle);
//  * a WLC spring at or past l_max is the membrane's own std::domain_error, after the
//    adaptive sub-steps reached cell.max_substeps (transit_loop.cpp names it).
#include "ctc/system.hpp"
#include "ctc/transit_samplers.hpp"

namespace biofsi::ctc {

class TransitWatchdog {
public:
  static constexpr double max_step_travel = 0.5;  // r_c per step
  static constexpr int max_leaks = 0;

  explicit TransitWatchdog(const CtcSystem& system) : system_(system) {}
  void after_step() const;
  void after_sample(const CellSample& sample) const;

private:
  const CtcSystem& system_;
};

// "t = ... (step ...)": when, for every message of the run's failures.
std::string step_and_time(const CtcSystem& system);

}  // namespace biofsi::ctc
