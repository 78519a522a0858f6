#include "cilium/study_loop.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "cilium/study_summary.hpp"
#include "cilium/study_watchdog.hpp"
#include "core/stop_on_signal.hpp"

namespace biofsi::cilium {

namespace {

void check_stable(const flow::Fluid& fluid, long step, const char* which) {
  const auto inst = fluid.find_instability(0.3);
  if (inst.found) throw std::runtime_error(std::string(which) + ": " + inst.describe(step));
}

// Steps both channels up to step `target`; a stop request ends the run after a whole step
// (a resume continues from the last whole cycle's checkpoint).
// The cilium's watchdog (study_watchdog.hpp) runs after every step, the fluid's at every sample.
void step_to(StudyChannels& channels, long target, io::ProgressLine& progress, int checkpointed) {
  auto& channel = channels.channel;
  while (channel.step_count() < target) {
    try {
      channel.step();
    } catch (const structure::FilamentUnstable& e) {
      throw_unstable(channel, e.what());
    }
    if (channel.has_cilium()) check_cilium(channel);
    if (channels.reference) channels.reference->step();
    progress.update(std::uint64_t(channels.channel.step_count()));
    if (core::stop_requested())
      throw core::Interrupted("cilium: interrupted by " + core::stop_signal_name() + " at step " +
                              std::to_string(channels.channel.step_count()) + "; the checkpoint holds " +
                              std::to_string(checkpointed) + " whole cycles (biofsi cilium --resume continues)");
  }
}

}  // namespace

PeriodicStop::PeriodicStop(int min_periods, int max_periods, double periodic_tolerance,
                           std::function<void(const StudyProgress&)> checkpoint)
    : min_periods_(min_periods), max_periods_(max_periods), tolerance_(periodic_tolerance),
      checkpoint_(std::move(checkpoint)) {}

std::optional<StudyEnd> study_end(int periods, double change, int min_periods, int max_periods, double tolerance) {
  if (periods >= min_periods && change < tolerance) return StudyEnd::periodic;
  if (periods >= max_periods) return StudyEnd::max_periods;
  return std::nullopt;
}

std::optional<StudyEnd> PeriodicStop::end_of_cycle(const StudyProgress& now, double change) {
  checkpoint_(now);  // the state a resume continues from (also to extend a finished run)
  return study_end(now.periods, change, min_periods_, max_periods_, tolerance_);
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
      step_to(channels, std::lround(double(++o.last.sample) * T / S), progress, cycle);
      check_stable(channels.channel.fluid(), channels.channel.step_count(), "cilium channel");
      writers.write(cycle, k, sampler.sample(k));
    }
    o.recorded = sampler.take();
    auto deflection = o.recorded.column(&CiliumSample::tip_deflection);
    o.change = o.last.deflection.empty() ? INFINITY : cycle_change(o.last.deflection, deflection);
    o.last.periods = cycle + 1;
    o.last.change = o.change;
    o.last.deflection = std::move(deflection);
    if (const auto end = policy.end_of_cycle(o.last, o.change)) {
      o.end = *end;
      return o;
    }
  }
}

}  // namespace biofsi::cilium
