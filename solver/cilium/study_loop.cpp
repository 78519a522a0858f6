#include "cilium/study_loop.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "cilium/study_summary.hpp"

namespace biofsi::cilium {

namespace {

void check_stable(const flow::Fluid& fluid, long step, const char* which) {
  const auto inst = fluid.find_instability(0.3);
  if (inst.found) throw std::runtime_error(std::string(which) + ": " + inst.describe(step));
}

// Steps both channels up to step `target`.
void step_to(StudyChannels& channels, long target, io::ProgressLine& progress) {
  while (channels.channel.step_count() < target) {
    channels.channel.step();
    if (channels.reference) channels.reference->step();
    progress.update(std::uint64_t(channels.channel.step_count()));
  }
}

}  // namespace

PeriodicStop::PeriodicStop(int min_periods, int max_periods, double periodic_tolerance,
                           std::function<void(const StudyProgress&)> checkpoint)
    : min_periods_(min_periods), max_periods_(max_periods), tolerance_(periodic_tolerance),
      checkpoint_(std::move(checkpoint)) {}

std::optional<StudyEnd> PeriodicStop::end_of_cycle(const StudyProgress& now, double change) {
  checkpoint_(now);  // the state a resume continues from (also to extend a finished run)
  if (now.periods >= min_periods_ && change < tolerance_) return StudyEnd::periodic;
  if (now.periods >= max_periods_) return StudyEnd::max_periods;
  return std::nullopt;
}

LoopOutcome run_cycles(StudyChannels& channels, CycleSampler& sampler, SampleWriters& writers, CyclePolicy& policy,
                       io::ProgressLine& progress, StudyProgress start) {
  const double T = channels.channel.setup().period;
  const int S = sampler.samples_per_period();
  LoopOutcome o;
  o.last = std::move(start);
  for (int cycle = o.last.periods;; ++cycle) {
    writers.start_cycle();
    for (int k = 0; k < S; ++k) {
      step_to(channels, std::lround(double(++o.last.sample) * T / S), progress);
      writers.write(cycle, k, sampler.sample(k));
    }
    check_stable(channels.channel.fluid(), channels.channel.step_count(), "cilium channel");
    o.recorded = sampler.take();
    auto deflection = o.recorded.column(&CiliumSample::tip_deflection);
    o.change = o.last.deflection.empty() ? INFINITY : cycle_change(o.last.deflection, deflection);
    o.last.periods = cycle + 1;
    o.last.deflection = std::move(deflection);
    if (const auto end = policy.end_of_cycle(o.last, o.change)) {
      o.end = *end;
      return o;
    }
  }
}

}  // namespace biofsi::cilium
