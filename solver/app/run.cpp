// `biofsi run`: validate everything, then create the run directory, then run.
// Any scene problem surfaces before the folder exists, so a bad scene leaves
// nothing behind (exit 2); an unstable run keeps what it wrote (exit 3).
#include <omp.h>

#include <iostream>

#include <fmt/format.h>

#include "app/build_info.hpp"
#include "app/commands.hpp"
#include "app/disk_space.hpp"
#include "app/fluid_case.hpp"
#include "app/fluid_scene.hpp"
#include "app/run_folder.hpp"
#include "app/run_outputs.hpp"
#include "app/time_loop.hpp"
#include "core/stop_on_signal.hpp"
#include "io/run_directory.hpp"

namespace biofsi::app {
namespace {

// Allocates the lattice (the largest allocation) before any folder exists.
flow::Fluid make_fluid(const FluidCase& c) {
  flow::Fluid fluid(c.setup);
  fluid.initialize_uniform(c.initial_density, c.initial_velocity);
  return fluid;
}

void report_finished(const io::RunDirectory& run, const FluidCase& c, const LoopResult& r) {
  const double updates = double(c.cells()) * double(r.steps_done);
  const double mlups = r.seconds > 0 ? updates / r.seconds / 1e6 : 0;
  fmt::print("biofsi: {}: {} steps of {} cells in {:.3g} s wall time: {:.3g} MLUPS ({} threads)\n", run.root().string(),
             r.steps_done, c.cells(), r.seconds, mlups, omp_get_max_threads());
}

int report_unstable(io::RunDirectory& run, const io::Scene& scene, const RunOutputs& outputs, const LoopResult& r) {
  const std::string what = r.instability->describe(r.unstable_step);
  std::cerr << "biofsi: scene " << scene.file().string() << ": " << what << "\n";
  const std::string kept = outputs.last_field_step()
                               ? "the fields of step " + std::to_string(*outputs.last_field_step()) + " (" +
                                     outputs.last_field_file().filename().string() + ")"
                               : "no fields (output.vtk_every = 0 writes only the final one)";
  std::cerr << "biofsi: kept in " << run.root().string() << ": the CSV rows written so far and " << kept << "\n";
  run.close(io::RunOutcome::unstable, what);
  return exit_code::unstable;
}

int report_interrupted(io::RunDirectory& run, const flow::Fluid& fluid) {
  const std::string what = "interrupted by " + core::stop_signal_name() + " at step " + std::to_string(fluid.time()) +
                           ": the CSV rows and fields written so far are kept";
  std::cerr << "biofsi: " << what << "\n";
  run.close(io::RunOutcome::interrupted, what);
  return exit_code::interrupted;
}

int run_in(io::RunDirectory& run, const io::Scene& scene, const FluidCase& c, flow::Fluid& fluid) {
  RunOutputs outputs(run, c);
  run.commit();
  const LoopResult r = run_time_loop(fluid, c, outputs, scene.name());
  if (r.instability) return report_unstable(run, scene, outputs, r);
  if (r.interrupted) return report_interrupted(run, fluid);
  outputs.write_profile(fluid);
  run.close(io::RunOutcome::finished);
  report_finished(run, c, r);
  return exit_code::done;
}

}  // namespace

int run_command(const CommandLine& cl) {
  const io::Scene scene = io::Scene::load(fluid_scene_schema(), cl.scene, cl.overrides);
  const FluidCase c = build_fluid_case(scene);
  check_disk_space(scene, "run.steps", cl.results, fluid_output_bytes(c));
  flow::Fluid fluid = make_fluid(c);
  core::stop_point("setup, before the run folder was made");
  io::RunDirectory run = create_run_directory(cl, scene);
  try {
    return run_in(run, scene, c, fluid);
  } catch (const std::exception& e) {
    if (run.committed() && !run.closed()) run.close(io::RunOutcome::failed, e.what());
    throw;
  }
}

}  // namespace biofsi::app
