#pragma once
// The time loop of a transit (ctc/transit.hpp): step by step until the cell has travelled
// the transit length, run.max_time is reached or the policy stops it. What is measured is
// the sampler's (transit_samplers.hpp), what is written the writers' (transit_writers.hpp);
// the loop steps the system, calls them when due and asks the policy after every step
// whether to stop. A run lifecycle (signals, the run's status, checkpoints) is a StepPolicy: it
// hooks in there and nowhere else. A system that has taken steps (loaded from a checkpoint)
// continues from its step, without the initial sample.
#include <memory>
#include <optional>

#include "core/stop_on_signal.hpp"
#include "ctc/system.hpp"
#include "ctc/transit_samplers.hpp"
#include "ctc/transit_writers.hpp"
#include "io/progress.hpp"

namespace biofsi::ctc {

class StepPolicy {
public:
  virtual ~StepPolicy() = default;
  // Polled once after every step: true ends the run with that step, sampled as a last one.
  virtual bool stop_now() = 0;
  // After step `step` is written as any step of a run that goes on (its regular sample and
  // snapshot, not those a stop adds): the state a resume continues from. `stopping`: stop_now()
  // has just ended the run. Not called for the run's last step.
  virtual void at_rest(long /*step*/, bool /*stopping*/) {}
};

// The transit's own policy: SIGINT/SIGTERM stop the run at the end of the step (core/stop_on_signal.hpp).
class StopOnSignalPolicy final : public StepPolicy {
public:
  bool stop_now() override { return stop_.requested(); }

private:
  core::StopOnSignal stop_;
};

// The system and the sampler a transit begins with: built from the parameters (step 0), or
// loaded from a checkpoint (resume_start, transit_checkpoint.hpp) with how far the writers had
// got then. Held by pointer: the sampler refers to the system.
struct TransitStart {
  std::unique_ptr<CtcSystem> system;
  std::unique_ptr<TransitSampler> sampler;
  std::optional<WrittenSoFar> resumed;
  static TransitStart fresh(const CtcParameters& parameters);
};

// When the loop samples, snapshots and stops, in steps (from run.*).
struct TransitSchedule {
  long sample_every = 1, snapshot_every = 0;  // 0: no snapshots
  long max_steps = 0;
  double length = 0;  // the transit length the cell travels
  static TransitSchedule of(const CtcSystem& system);
};

struct TransitOutcome {
  bool finished = false;     // the cell travelled the transit length (else run.max_time or a stop)
  bool interrupted = false;  // the policy stopped the run (possibly in its finishing step)
  bool ended = false;        // the run reached its end: finished, or run.max_time (nothing to resume)
  CellState last;            // the last sampled state
};

// Samples (and snapshots) the initial state, then steps until the end. Throws
// std::runtime_error naming the time, the cause and the parameters when the run goes unstable:
// the membrane's own failures and the watchdogs of transit_watchdog.hpp.
TransitOutcome run_steps(CtcSystem& system, const TransitSchedule& schedule, TransitSampler& sampler,
                         TransitWriters& writers, StepPolicy& policy, io::ProgressLine& progress);

}  // namespace biofsi::ctc
