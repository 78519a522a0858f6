// `biofsi ctc SCENE.ini`: one chapter-6 transit. Like `biofsi run`: the scene is checked
// before the run folder exists; an unstable run keeps what it wrote and exits 3.
// `biofsi ctc --resume RUN_FOLDER` continues it from its checkpoint (ctc/transit_checkpoint.hpp),
// bit for bit; every refusal (no checkpoint, a damaged one, another scene's) comes before the
// folder is touched, so run.json stays as it was.
#include <cstdio>
#include <functional>
#include <iostream>
#include <string>
#include <utility>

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
#include "ctc/transit_checkpoint.hpp"
#include "io/checkpoint_file.hpp"
#include "io/run_directory.hpp"
#include "io/run_lock.hpp"

namespace biofsi::app {

namespace {

// The key a resume may change: how often it checkpoints changes nothing it computes.
constexpr const char* resume_may_change = "run.checkpoint_every";

// The scene's keys and values but resume_may_change: a checkpoint is of this case or refused.
std::uint64_t case_fingerprint(const io::Scene& scene) {
  std::string text;
  for (const auto& spec : ctc_scene_schema().keys())
    if (spec.key != resume_may_change) text += spec.key + '=' + scene.value_text(spec.key) + '\n';
  return ctc::checkpoint_fingerprint(text);
}

void print_start(const ctc::CtcParameters& p, long step) {
  fmt::print("biofsi ctc: {} vessel, f = {:g}, K_b = {:g}, dt = {:g}, seed {}, {} {:.0f} steps\n",
             ctc::to_string(p.vessel), p.fluid.force_density, p.cell.membrane.bending_stiffness, p.fluid.dt, p.run.seed,
             step ? "from step " + std::to_string(step) + " up to" : std::string("up to"), p.run.max_time / p.fluid.dt);
  std::fflush(stdout);
}

// `begin` builds the system inside the study, so that a fresh system's failure is the run's.
int run_and_close(io::RunDirectory& run, const io::Scene& scene, const std::function<ctc::TransitStart()>& begin) {
  run.commit();
  return run_study_and_close(run, scene, [&] {
    ctc::TransitStart start = begin();
    const ctc::TransitSummary r = ctc::run_transit(start, run.root(), case_fingerprint(scene));
    fmt::print("biofsi ctc: {}: {} at t = {:.4g} ({} steps, {} particles) in {:.3g} s; mean bonds {:.4g}, max {}, "
               "area expansion max {:.3g}%, leaks max {}; membrane sub-steps mean {:.3g}, max {}\n",
               run.root().string(), r.finished ? "transit done" : "transit NOT done by run.max_time", r.transit_time,
               r.steps, r.particles, r.seconds, r.mean_bonds, r.max_bonds, 100 * r.max_area_expansion, r.max_leaks,
               r.mean_substeps, r.max_substeps);
  });
}

int resume(const CommandLine& cl) {
  const std::string where = "--resume " + cl.resume->string() + ": ";
  for (const auto& o : cl.overrides)
    if (o.rfind(std::string(resume_may_change) + "=", 0) != 0)
      throw UsageError(where + "--set " + o + ": only " + resume_may_change +
                       " may change on a ctc resume (it continues the same run bit for bit)");
  if (!std::filesystem::exists(cl.scene)) throw UsageError(where + "no run there (scene.ini missing)");
  const io::Scene scene = io::Scene::load(ctc_scene_schema(), cl.scene, cl.overrides);
  const ctc::CtcParameters p = build_ctc_case(scene);
  check_ctc_run(scene, p);
  io::RunLock lock(*cl.resume);  // owned before anything is read: a running run is refused
  const std::filesystem::path file = ctc::checkpoint_file(*cl.resume);
  if (!std::filesystem::exists(file)) throw UsageError(where + "no checkpoint there (checkpoint/ctc_state.bin)");
  ctc::TransitStart start;
  try {
    const ctc::CheckpointHeader h = ctc::read_checkpoint_header(file);
    if (h.ended) {
      fmt::print("biofsi ctc: nothing left to run: {} ended at step {}\n", cl.resume->string(), h.step);
      return exit_code::done;
    }
    start = ctc::resume_start(p, *cl.resume, case_fingerprint(scene));
  } catch (const io::CheckpointError&) {
    throw;  // names the file and the fault itself (exit 2, as for a cilium checkpoint)
  } catch (const std::runtime_error& e) {
    throw UsageError(where + e.what());
  }
  print_start(p, start.system->step_count());
  io::RunDirectory run = io::RunDirectory::reopen(*cl.resume, std::move(lock));
  return run_and_close(run, scene, [&] { return std::move(start); });
}

}  // namespace

int ctc_command(const CommandLine& cl) {
  if (cl.resume) return resume(cl);
  const io::Scene scene = io::Scene::load(ctc_scene_schema(), cl.scene, cl.overrides);
  const ctc::CtcParameters p = build_ctc_case(scene);
  check_ctc_run(scene, p);
  check_disk_space(scene, "run.max_time", cl.results, ctc_output_bytes(p));
  print_start(p, 0);
  core::stop_point("setup, before the run folder was made");
  io::RunDirectory run = create_run_directory(cl, scene);
  return run_and_close(run, scene, [&] { return ctc::TransitStart::fresh(p); });
}

}  // namespace biofsi::app
