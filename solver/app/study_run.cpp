#include "app/study_run.hpp"

#include <iostream>
#include <stdexcept>
#include <string>

#include "app/commands.hpp"
#include "core/stop_on_signal.hpp"
#include "io/checkpoint_file.hpp"
#include "io/write_error.hpp"

namespace biofsi::app {

namespace {

// One line on stderr, the same reason in run.json, and the exit code of the failure contract.
int close_as(io::RunDirectory& run, io::RunOutcome outcome, const std::string& line, const std::string& why, int code) {
  std::cerr << "biofsi: " << line << "\n";
  run.close(outcome, why);
  return code;
}

}  // namespace

int run_study_and_close(io::RunDirectory& run, const io::Scene& scene, const std::function<void()>& study) {
  try {
    study();
    run.close(io::RunOutcome::finished);
    return exit_code::done;
  } catch (const core::Interrupted& e) {
    return close_as(run, io::RunOutcome::interrupted, e.what(), e.what(), exit_code::interrupted);
  } catch (const io::WriteError& e) {  // a full disk: what was written is kept
    return close_as(run, io::RunOutcome::failed, e.what(), e.what(), exit_code::failed);
  } catch (const io::CheckpointError& e) {  // a checkpoint that changed under the run
    return close_as(run, io::RunOutcome::failed, e.what(), e.what(), exit_code::failed);
  } catch (const std::runtime_error& e) {
    return close_as(run, io::RunOutcome::unstable, "scene " + scene.file().string() + ": " + e.what(), e.what(),
                    exit_code::unstable);
  }
}

}  // namespace biofsi::app
