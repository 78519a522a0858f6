// `biofsi cilium SCENE.ini`: one chapter-4/5 case to its periodic state.
// Like `biofsi run`: the scene is checked before the run folder exists.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "app/build_info.hpp"
#include "app/cilium_checks.hpp"
#include "app/cilium_scene.hpp"
#include "app/commands.hpp"
#include "app/disk_space.hpp"
#include "app/fluid_case.hpp"
#include "app/run_folder.hpp"
#include "app/study_run.hpp"
#include "app/wall_time.hpp"
#include "cilium/study_channels.hpp"
#include "cilium/study_checkpoint.hpp"
#include "cilium/study_loop.hpp"
#include "core/format.hpp"
#include "core/stop_on_signal.hpp"
#include "io/run_directory.hpp"
#include "io/run_lock.hpp"
#include "lattice/d3q19.hpp"
#include "units/cost.hpp"

namespace biofsi::app {

namespace {
// A resume may only change the run control (more cycles, another tolerance;
// a finished run can so be extended): anything else would continue a
// different case from this one's state.
void check_resume_overrides(const CommandLine& cl) {
  for (const auto& o : cl.overrides)
    if (o.rfind("run.", 0) != 0) throw UsageError("--resume: --set " + o + ": only run.* keys may change on a resume");
  if (!std::filesystem::exists(cilium::checkpoint_file(*cl.resume / "checkpoint")))
    throw UsageError("--resume " + cl.resume->string() + ": no checkpoint there (checkpoint/study.ckpt)");
}

// A warm start may change what only sets the discretisation (resolution, tau, collision
// model) and the run control; any other key would start another case from this one's state.
bool may_differ_on_warm_start(const std::string& key) {
  return key == "name" || key == "fluid.tau" || key == "fluid.collision" || key == "fluid.mrt_magic" ||
         key.rfind("resolution.", 0) == 0 || key.rfind("run.", 0) == 0;
}

cilium::StudyControl::WarmStart warm_start_source(const std::filesystem::path& dir, const io::Scene& scene) {
  const std::string where = "--from " + dir.string() + ": ";
  if (!std::filesystem::exists(dir / "scene.ini")) throw UsageError(where + "no run there (scene.ini missing)");
  if (!std::filesystem::exists(cilium::checkpoint_file(dir / "checkpoint")))
    throw UsageError(where + "no checkpoint there (checkpoint/study.ckpt): the run has not finished a cycle");
  const io::Scene source = io::Scene::load(cilium_scene_schema(), dir / "scene.ini", {});
  for (const auto& spec : cilium_scene_schema().keys())
    if (!may_differ_on_warm_start(spec.key) && source.value_text(spec.key) != scene.value_text(spec.key))
      throw UsageError(where + spec.key + " = " + source.value_text(spec.key) + " there, " +
                       scene.value_text(spec.key) +
                       " here: a warm start continues the same case (only resolution.*, fluid.tau, "
                       "fluid.collision, fluid.mrt_magic and run.* may differ)");
  const CiliumCase from = build_cilium_case(source);
  // Verified whole before this run's folder exists (a corrupt source is io::CheckpointError, exit 2).
  cilium::read_progress(
      dir / "checkpoint",
      cilium::checkpoint_kind(cilium::lattice_setup(from.physical, from.resolution), from.control.reference));
  return {from.resolution, dir / "checkpoint"};
}

// The coupled step of this case (both channels) timed now (app/wall_time.hpp): per period and
// up to run.max_periods.
void print_wall_time(const CiliumCase& c, const cilium::LatticeSetup& s) {
  cilium::StudyChannels channels(c.physical, c.resolution, c.control.reference);
  const double rate = measure_steps_per_second([&] {
    channels.channel.step();
    if (channels.reference) channels.reference->step();
  });
  fmt::print("wall time: per period {}; up to run.max_periods = {}: {}\n",
             wall_time_estimate(s.period, rate, "steps", "the coupled step of this case"), c.control.max_periods,
             duration_text(s.period * c.control.max_periods / rate));
}

// The case's size and cost, the line every run starts with.
double print_size(const CiliumCase& c, const cilium::LatticeSetup& s) {
  // Both channels' cells (the reference: one nz-cell column) times the steps of a period.
  const double per_period = double(s.extent.cells() + (c.control.reference ? s.extent.nz : 0)) * s.period;
  fmt::print("biofsi cilium: {} x {} x {} cells, tau {:.3g}, dx {:.3g} m, dt {:.3g} s, {:.0f} steps per period,"
             " h = {:.2f} cells; cost up to {:.3g} cell updates ({} periods)\n",
             s.extent.nx, s.extent.ny, s.extent.nz, c.resolution.tau, s.units.dx(), s.units.dt(), s.period, s.h,
             per_period * c.control.max_periods, c.control.max_periods);
  std::fflush(stdout);
  return per_period;
}

// `--plan` and `describe`: the size, the dimensionless numbers and memory, the wall time of
// the coupled step timed now, and what the pre-flight would refuse as a warning (exit 0).
int print_plan(const io::Scene& scene, const CiliumCase& c, const cilium::LatticeSetup& s) {
  const double per_period = print_size(c, s);
  // one line for scripts (reproductions/sweep.sh sums it over a sweep)
  fmt::print(
      "plan: cells_per_length={} cells={} steps_per_period={:.0f} max_periods={} cell_updates_per_period={:.6g}\n",
      c.resolution.cells_per_length, s.extent.cells(), s.period, c.control.max_periods, per_period);
  const double bytes = fluid_memory_bytes(s.extent) * (1.0 + 1.0 / (double(s.extent.nx) * s.extent.ny));
  fmt::print("Re_peak {:.4g}, Wo {:.4g}, Mach u0/c_s {:.3g} (u0 = {:.3g} lattice), memory about {} bytes of the {} "
             "available\n",
             c.physical.reynolds_peak, c.physical.womersley, lattice::mach_number(s.peak_velocity), s.peak_velocity,
             core::short_number(bytes), core::short_number(units::available_memory_bytes()));
  try {
    check_cilium_run(scene, c, s);
  } catch (const io::SceneError& e) {
    fmt::print("warning: biofsi cilium refuses this scene: {}\n", e.what());
    return exit_code::done;  // not timed: the case may not fit or not be stable
  }
  print_wall_time(c, s);
  return exit_code::done;
}

int run_case(io::RunDirectory& run, const io::Scene& scene, const CiliumCase& c) {
  return run_study_and_close(run, scene, [&] {
    const auto r = cilium::run_study(c.physical, c.resolution, c.control, run.root());
    fmt::print("biofsi cilium: {}: {} periods ({}) in {:.3g} s\n", run.root().string(), r.periods,
               r.periodic ? "periodic" : "NOT periodic within run.max_periods", r.seconds);
  });
}

// A resume owns the folder first, then verifies the checkpoint (a refusal, exit 2, leaves
// run.json as it was), then asks whether anything is left to run (if not: exit 0, nothing
// changed), and only then reopens run.json.
int resume_case(const std::filesystem::path& dir, const io::Scene& scene, const CiliumCase& c,
                const cilium::LatticeSetup& s) {
  io::RunLock lock(dir);
  const auto done = cilium::read_progress(dir / "checkpoint", cilium::checkpoint_kind(s, c.control.reference));
  const auto& k = c.control;
  if (const auto end =
          cilium::study_end(done.periods, done.change, k.min_periods, k.max_periods, k.periodic_tolerance)) {
    fmt::print("biofsi cilium: nothing left to run: {} holds {} whole cycles, {} (--set run.max_periods=N extends "
               "a run that is not periodic)\n",
               dir.string(), done.periods,
               *end == cilium::StudyEnd::periodic ? "periodic" : "run.max_periods = " + std::to_string(k.max_periods));
    return exit_code::done;
  }
  io::RunDirectory run = io::RunDirectory::reopen(dir, std::move(lock));
  return run_case(run, scene, c);
}
}  // namespace

int cilium_command(const CommandLine& cl) {
  if (cl.resume) check_resume_overrides(cl);
  const io::Scene scene = io::Scene::load(cilium_scene_schema(), cl.scene, cl.overrides);
  CiliumCase c = build_cilium_case(scene);
  c.control.resume = cl.resume.has_value();
  if (cl.from) c.control.warm_start = warm_start_source(*cl.from, scene);
  const auto s = cilium::lattice_setup(c.physical, c.resolution);
  if (cl.plan) return print_plan(scene, c, s);
  check_cilium_run(scene, c, s);
  print_size(c, s);
  check_disk_space(scene, "run.max_periods", cl.resume ? *cl.resume : cl.results, cilium_output_bytes(c, s));
  core::stop_point("setup, before the run folder was touched");
  if (cl.resume) return resume_case(*cl.resume, scene, c, s);
  io::RunDirectory run = create_run_directory(cl, scene);
  run.commit();
  return run_case(run, scene, c);
}

}  // namespace biofsi::app
