// `biofsi ctc SCENE.ini`: one chapter-6 transit. Like `biofsi run`: the scene is checked
// before the run folder exists; an unstable run keeps what it wrote and exits 3.
#include <cstdio>
#include <iostream>

#include <fmt/format.h>

#include "app/build_info.hpp"
#include "app/commands.hpp"
#include "app/ctc_checks.hpp"
#include "app/ctc_scene.hpp"
#include "app/disk_space.hpp"
#include "app/run_folder.hpp"
#include "app/study_run.hpp"
#include "core/stop_on_signal.hpp"
#include "ctc/transit.hpp"
#include "io/run_directory.hpp"

namespace biofsi::app {

int ctc_command(const CommandLine& cl) {
  const io::Scene scene = io::Scene::load(ctc_scene_schema(), cl.scene, cl.overrides);
  const ctc::CtcParameters p = build_ctc_case(scene);
  check_ctc_run(scene, p);
  fmt::print("biofsi ctc: {} vessel, f = {:g}, K_b = {:g}, dt = {:g}, seed {}, up to {:.0f} steps\n",
             ctc::to_string(p.vessel), p.fluid.force_density, p.cell.membrane.bending_stiffness, p.fluid.dt, p.run.seed,
             p.run.max_time / p.fluid.dt);
  std::fflush(stdout);
  check_disk_space(scene, "run.max_time", cl.results, ctc_output_bytes(p));
  core::stop_point("setup, before the run folder was made");
  io::RunDirectory run = create_run_directory(cl, scene);
  run.commit();
  return run_study_and_close(run, scene, [&] {
    const ctc::TransitSummary r = ctc::run_transit(p, run.root());
    fmt::print("biofsi ctc: {}: {} at t = {:.4g} ({} steps, {} particles) in {:.3g} s; mean bonds {:.4g}, max {}, "
               "area expansion max {:.3g}%, leaks max {}; membrane sub-steps mean {:.3g}, max {}\n",
               run.root().string(), r.finished ? "transit done" : "transit NOT done by run.max_time", r.transit_time,
               r.steps, r.particles, r.seconds, r.mean_bonds, r.max_bonds, 100 * r.max_area_expansion, r.max_leaks,
               r.mean_substeps, r.max_substeps);
  });
}

}  // namespace biofsi::app
