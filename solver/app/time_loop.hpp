#pragma once
// The time loop of a fluid run: force schedule, steps, instability scans and
// the output times. It writes nothing itself; RunOutputs does.
#include <optional>
#include <string>

#include "app/fluid_case.hpp"
#include "app/run_outputs.hpp"
#include "flow/fluid.hpp"

namespace biofsi::app {

struct LoopResult {
  long steps_done = 0;
  double seconds = 0;                            // wall time of the loop, outputs included
  std::optional<flow::Instability> instability;  // set when the run stopped unstable
  long unstable_step = 0;
  bool interrupted = false;  // a stop request (SIGINT/SIGTERM) ended it after a whole step
};

// Runs c.run.steps steps from the fluid's current state. Samples at step 0,
// every output.every steps and at the end; fields every output.vtk_every
// steps (and at 0) or only at the end; scans for instability every
// run.check_every steps and before every field and the end, so no field of
// an unstable state is written; a stop request ends it after the current step.
// The progress line shows `label`.
LoopResult run_time_loop(flow::Fluid& fluid, const FluidCase& c, RunOutputs& outputs, const std::string& label);

}  // namespace biofsi::app
