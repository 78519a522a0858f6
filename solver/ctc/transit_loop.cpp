#include "ctc/transit_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "ctc/transit_watchdog.hpp"

namespace biofsi::ctc {

namespace {

std::string describe_state(const CtcSystem& system) {
  const CtcParameters& p = system.parameters();
  return fmt::format("{}, dt = {:g}, f = {:g}, K_b = {:g}, mu0 = {:g}, K_s = {:g}", step_and_time(system), p.fluid.dt,
                     p.fluid.force_density, p.cell.membrane.bending_stiffness, p.cell.membrane.wlc.shear_modulus,
                     p.bonds.spring_constant);
}

// Written first, then checked: what the run saw when it broke stays in series.csv and leaks.csv.
void sample(const CtcSystem& system, const CellState& c, TransitSampler& sampler, TransitWriters& writers,
            const TransitWatchdog& watchdog) {
  const CellSample s = sampler.sample(c);
  writers.write_sample(s);
  if (!c.centre.allFinite() || !c.velocity.allFinite())
    throw std::runtime_error("ctc: the cell's centre or velocity is not finite at " + describe_state(system));
  watchdog.after_sample(s);
}

}  // namespace

TransitSchedule TransitSchedule::of(const CtcSystem& system) {
  const CtcParameters& p = system.parameters();
  TransitSchedule s;
  s.sample_every = std::max(1L, std::lround(p.run.sample_interval / p.fluid.dt));
  s.snapshot_every = p.run.snapshot_interval > 0 ? std::max(1L, std::lround(p.run.snapshot_interval / p.fluid.dt)) : 0;
  s.max_steps = std::lround(p.run.max_time / p.fluid.dt);
  s.length = system.transit_length();
  return s;
}

TransitStart TransitStart::fresh(const CtcParameters& parameters) {
  TransitStart start;
  start.system = std::make_unique<CtcSystem>(parameters);
  start.sampler = std::make_unique<TransitSampler>(*start.system);
  return start;
}

TransitOutcome run_steps(CtcSystem& system, const TransitSchedule& schedule, TransitSampler& sampler,
                         TransitWriters& writers, StepPolicy& policy, io::ProgressLine& progress) {
  const TransitWatchdog watchdog(system);
  const long first = system.step_count();  // 0, or the step of the checkpoint it was loaded from
  TransitOutcome o{false, false, first >= schedule.max_steps, sampler.initial()};
  const auto take_sample = [&] {
    o.last = cell_state_now(system);
    sample(system, o.last, sampler, writers, watchdog);
    if (o.last.travelled >= schedule.length) o.finished = true;
  };
  if (first == 0) {
    sample(system, o.last, sampler, writers, watchdog);
    if (schedule.snapshot_every) writers.write_snapshot();
  }
  try {
    for (long n = first + 1; n <= schedule.max_steps; ++n) {
      system.step();
      sampler.count_step();
      writers.write_bond_events();
      watchdog.after_step();
      o.interrupted = policy.stop_now();  // read once: this step then ends the run like the last one
      const bool last = n == schedule.max_steps, sampled = n % schedule.sample_every == 0 || last;
      if (sampled) take_sample();
      o.ended = o.finished || last;
      const bool snapshot = schedule.snapshot_every && (n % schedule.snapshot_every == 0 || o.ended);
      if (snapshot) writers.write_snapshot();
      if (!o.ended) policy.at_rest(n, o.interrupted);
      if (o.interrupted && !o.ended) {  // a stop samples and snapshots its step like the last one
        if (!sampled) take_sample();
        if (schedule.snapshot_every && !snapshot) writers.write_snapshot();
      }
      progress.update(static_cast<std::uint64_t>(n));
      if (o.finished || o.interrupted) break;
    }
  } catch (const std::domain_error& e) {  // a WLC spring reached l_max, a degenerate triangle, ...
    throw std::runtime_error(std::string("ctc: membrane unstable (") + e.what() + ") at " + describe_state(system) +
                             ", with cell.max_substeps = " + std::to_string(system.parameters().cell.max_substeps) +
                             " sub-steps: raise cell.max_substeps or lower fluid.dt");
  }
  return o;
}

}  // namespace biofsi::ctc
