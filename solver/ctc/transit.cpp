#include "ctc/transit.hpp"

#include <chrono>
#include <string>

#include "ctc/system.hpp"
#include "ctc/transit_loop.hpp"
#include "ctc/transit_samplers.hpp"
#include "ctc/transit_writers.hpp"
#include "io/progress.hpp"

namespace biofsi::ctc {

TransitSummary run_transit(const CtcParameters& parameters, const std::filesystem::path& directory) {
  const auto start = std::chrono::steady_clock::now();
  CtcSystem system(parameters);
  TransitSummary out;
  out.particles = system.particle_count();
  TransitWriters writers(directory, system);
  TransitSampler sampler(system);
  const TransitSchedule schedule = TransitSchedule::of(system);
  io::ProgressLine progress(directory.parent_path().filename().string(),
                            static_cast<std::uint64_t>(schedule.max_steps));
  StopOnSignalPolicy policy;  // SIGINT/SIGTERM: end after the current step, write the summary
  const TransitOutcome o = run_steps(system, schedule, sampler, writers, policy, progress);
  progress.finish();

  out.finished = o.finished;
  out.steps = system.step_count();
  out.transit_time = system.time();
  out.mean_speed = o.last.travelled / out.transit_time;
  sampler.summarise(out);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_bond_histogram(directory / "bond_histogram.csv", sampler.steps_with_bonds(), out.steps);
  write_summary(directory / "summary.csv", out);
  if (o.interrupted)
    throw core::Interrupted("ctc: interrupted by a signal at t = " + std::to_string(out.transit_time) + " (" +
                            std::to_string(out.steps) + " steps): summary.csv and the series up to there are written");
  return out;
}

}  // namespace biofsi::ctc
