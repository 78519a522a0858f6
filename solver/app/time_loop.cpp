#include "app/time_loop.hpp"

#include <chrono>

#include "core/stop_on_signal.hpp"
#include "io/progress.hpp"

namespace biofsi::app {
namespace {

bool every(long step, long interval) { return interval > 0 && step % interval == 0; }

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The force of the coming collision is also the one the half-force velocity
// of the current state uses (eq. 19), so it is set for the time the state
// is at: before the first step and after every step.
void apply_force(flow::Fluid& fluid, const ForcingSchedule& forcing) {
  if (forcing.type != ForcingType::none) fluid.set_uniform_force(forcing.at(fluid.time()));
}

}  // namespace

LoopResult run_time_loop(flow::Fluid& fluid, const FluidCase& c, RunOutputs& outputs, const std::string& label) {
  const long start = fluid.time(), end = start + c.run.steps;
  const double started = now_seconds();
  LoopResult result;
  io::ProgressLine progress(label, std::uint64_t(end), stderr);
  apply_force(fluid, c.forcing);
  outputs.sample(fluid);
  if (c.output.vtk_every > 0 || end == start) outputs.write_field(fluid);
  while (fluid.time() < end) {
    fluid.step();
    apply_force(fluid, c.forcing);
    const long t = fluid.time();
    progress.update(std::uint64_t(t));
    const bool last = t == end;
    const bool field_due = last || every(t, c.output.vtk_every);
    if (field_due || every(t, c.run.check_every)) {
      const flow::Instability bad = fluid.find_instability(c.run.max_speed);
      if (bad.found) {
        result.instability = bad;
        result.unstable_step = t;
        break;
      }
    }
    if (last || every(t, c.output.every)) outputs.sample(fluid);
    if (field_due) outputs.write_field(fluid);
    if (core::stop_requested()) {
      result.interrupted = !last;
      break;
    }
  }
  progress.finish();
  result.steps_done = fluid.time() - start;
  result.seconds = now_seconds() - started;
  return result;
}

}  // namespace biofsi::app
