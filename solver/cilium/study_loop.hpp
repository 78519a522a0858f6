#pragma once
// The time loop of a study (cilium/study.hpp): cycle by cycle, samples_per_period samples a
// cycle, each at the step nearest to its phase, until the policy ends the run. What is
// measured is the sampler's (study_samplers.hpp), what is written the writers'
// (study_writers.hpp); the loop only steps both channels and asks the policy at the end of
// every whole cycle whether to go on. A run lifecycle (a stop on a signal, checksummed
// checkpoints, the run's status) is a CyclePolicy: it hooks in there and nowhere else.
#include <functional>
#include <optional>

#include "cilium/study_checkpoint.hpp"
#include "cilium/study_samplers.hpp"
#include "cilium/study_writers.hpp"
#include "io/progress.hpp"

namespace biofsi::cilium {

enum class StudyEnd {
  periodic,     // two cycles' tip trajectories differ by less than the tolerance
  max_periods,  // the last allowed cycle is done, not periodic
};

class CyclePolicy {
public:
  virtual ~CyclePolicy() = default;
  // After every whole cycle: `change` is its tip trajectory's difference from the cycle
  // before (INFINITY for the first one). Keeps what a resume needs, then ends the run or not.
  virtual std::optional<StudyEnd> end_of_cycle(const StudyProgress& now, double change) = 0;
};

// The study's rule (StudyControl): periodic once change < tolerance after min_periods cycles,
// else done at max_periods cycles; nothing while neither holds. The policy below ends a run
// by it, and a resume asks it first whether the checkpoint has anything left to run.
std::optional<StudyEnd> study_end(int periods, double change, int min_periods, int max_periods, double tolerance);

// The study's own policy (StudyControl): a checkpoint after every cycle; periodic once
// change < periodic_tolerance after min_periods cycles, else at most max_periods cycles.
class PeriodicStop final : public CyclePolicy {
public:
  PeriodicStop(int min_periods, int max_periods, double periodic_tolerance,
               std::function<void(const StudyProgress&)> checkpoint);
  std::optional<StudyEnd> end_of_cycle(const StudyProgress& now, double change) override;

private:
  int min_periods_, max_periods_;
  double tolerance_;
  std::function<void(const StudyProgress&)> checkpoint_;
};

// What the loop hands back: why it ended, where it stands, the last cycle (the recorded
// one) and its change from the one before.
struct LoopOutcome {
  StudyEnd end = StudyEnd::max_periods;
  StudyProgress last;
  Cycle recorded;
  double change = 0;
};

// Runs cycles from `start` on (start.periods < the policy's last cycle) until the policy ends
// the run; the writers get every sample. A stop request (core/stop_on_signal.hpp) ends it
// after the current step with core::Interrupted, naming the step and the checkpointed cycles.
LoopOutcome run_cycles(StudyChannels& channels, CycleSampler& sampler, SampleWriters& writers, CyclePolicy& policy,
                       io::ProgressLine& progress, StudyProgress start);

}  // namespace biofsi::cilium
