#include "ctc/transit.hpp"

#include <chrono>
#include <functional>
#include <string>
#include <utility>

#include "ctc/system.hpp"
#include "ctc/transit_checkpoint.hpp"
#include "ctc/transit_loop.hpp"
#include "ctc/transit_samplers.hpp"
#include "ctc/transit_writers.hpp"
#include "io/progress.hpp"

namespace biofsi::ctc {

namespace {

// The transit's lifecycle: SIGINT/SIGTERM end the run after the current step
// (StopOnSignalPolicy), with a checkpoint of that step; one more every `every` steps (0: none).
class CheckpointingPolicy final : public StepPolicy {
public:
  CheckpointingPolicy(long every, std::function<void()> save) : every_(every), save_(std::move(save)) {}
  bool stop_now() override { return signal_.stop_now(); }
  void at_rest(long step, bool stopping) override {
    if (stopping || (every_ > 0 && step % every_ == 0)) save_();
  }

private:
  StopOnSignalPolicy signal_;
  long every_;
  std::function<void()> save_;
};

}  // namespace

TransitSummary run_transit(TransitStart& start, const std::filesystem::path& directory, std::uint64_t fingerprint) {
  const auto clock = std::chrono::steady_clock::now();
  CtcSystem& system = *start.system;
  TransitSampler& sampler = *start.sampler;
  TransitSummary out;
  out.particles = system.particle_count();
  if (start.resumed) cut_back(directory, *start.resumed);
  TransitWriters writers(directory, system, start.resumed);
  const TransitSchedule schedule = TransitSchedule::of(system);
  io::ProgressLine progress(directory.parent_path().filename().string(),
                            static_cast<std::uint64_t>(schedule.max_steps));
  const auto checkpoint = [&](bool ended) {
    write_checkpoint(checkpoint_file(directory), {fingerprint, system.step_count(), ended, writers.written()}, system,
                     sampler);
  };
  CheckpointingPolicy policy(system.parameters().run.checkpoint_every, [&] { checkpoint(false); });
  const TransitOutcome o = run_steps(system, schedule, sampler, writers, policy, progress);
  progress.finish();
  if (o.ended) checkpoint(true);

  out.finished = o.finished;
  out.steps = system.step_count();
  out.transit_time = system.time();
  out.mean_speed = o.last.travelled / out.transit_time;
  sampler.summarise(out);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock).count();
  write_bond_histogram(directory / "bond_histogram.csv", sampler.steps_with_bonds(), out.steps);
  write_summary(directory / "summary.csv", out);
  if (o.interrupted)
    throw core::Interrupted("ctc: interrupted by a signal at t = " + std::to_string(out.transit_time) + " (" +
                            std::to_string(out.steps) + " steps): summary.csv and the series up to there are written" +
                            (o.ended ? "" : ", and checkpoint/ctc_state.bin for `biofsi ctc --resume`"));
  return out;
}

}  // namespace biofsi::ctc
