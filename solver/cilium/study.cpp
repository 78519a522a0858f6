#include "cilium/study.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "cilium/study_loop.hpp"
#include "cilium/study_setup.hpp"
#include "cilium/study_summary.hpp"
#include "cilium/study_writers.hpp"
#include "io/progress.hpp"

namespace biofsi::cilium {

void StudyControl::validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("study control: " + what); };
  if (min_periods < 1 || max_periods < min_periods)
    fail("need 1 <= min_periods <= max_periods (got " + std::to_string(min_periods) + ", " +
         std::to_string(max_periods) + ")");
  if (!(periodic_tolerance > 0)) fail("periodic_tolerance must be > 0");
  if (samples_per_period < 8 || samples_per_period % 2 != 0)
    fail("samples_per_period = " + std::to_string(samples_per_period) + " must be even and >= 8");
  if (profiles_per_period < 1 || profiles_per_period > samples_per_period)
    fail("profiles_per_period must be in [1, samples_per_period]");
  if (fields_per_period < 0 || (fields_per_period > 0 && samples_per_period % fields_per_period != 0))
    fail("fields_per_period = " + std::to_string(fields_per_period) +
         " must be 0 or divide samples_per_period = " + std::to_string(samples_per_period));
}

StudyResult run_study(const PhysicalParameters& physical, const Resolution& resolution, const StudyControl& control,
                      const std::filesystem::path& out) {
  control.validate();
  if (!physical.with_cilium) throw std::invalid_argument("run_study: the study needs the cilium (with_cilium)");
  if (physical.womersley <= 0) throw std::invalid_argument("run_study: needs an oscillating drive (womersley > 0)");
  const auto t0 = std::chrono::steady_clock::now();
  StudyChannels channels(physical, resolution, control.reference);
  const StudyProgress start = begin_study(physical, control, channels, out);
  SampleWriters writers(out, channels, control.samples_per_period, control.fields_per_period, control.resume);
  const auto& setup = channels.channel.setup();
  io::ProgressLine progress("cilium Re=" + std::to_string(physical.reynolds_peak) +
                                " Wo=" + std::to_string(physical.womersley),
                            std::uint64_t(std::ceil(control.max_periods * setup.period)), stderr,
                            control.progress ? std::nullopt : std::optional(io::ProgressStyle::off));
  CycleSampler sampler(channels, control.samples_per_period, control.profiles_per_period);
  PeriodicStop policy(control.min_periods, control.max_periods, control.periodic_tolerance,
                      [&](const StudyProgress& now) { save_checkpoint(out / "checkpoint", channels, now); });
  const LoopOutcome o = run_cycles(channels, sampler, writers, policy, progress, start);
  progress.finish();

  const double stress_scale = setup.units.scale(units::dim::pressure);
  write_profiles(out / "profiles.csv", o.recorded, setup.filament.length);
  write_osi(out / "osi.csv", o.recorded, setup.extent.nx, setup.extent.ny, stress_scale);
  StudyResult result;
  result.periods = o.last.periods;
  result.periodic = o.end == StudyEnd::periodic;
  result.values = cycle_values(o.recorded, channels.reference != nullptr);
  auto& v = result.values;
  v["cycle_to_cycle_change"] = o.change;
  v["periods"] = result.periods;
  v["periodic"] = result.periodic;
  add_run_values(v, channels, resolution, control);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  v["wall_seconds"] = result.seconds;
  write_summary(out / "summary.csv", v);
  return result;
}

}  // namespace biofsi::cilium
