#include "app/study_run.hpp"

#include <iostream>
#include <stdexcept>

#include "app/commands.hpp"
#include "core/stop_on_signal.hpp"

namespace biofsi::app {

int run_study_and_close(io::RunDirectory& run, const io::Scene& scene, const std::function<void()>& study) {
  try {
    study();
    run.close(io::RunOutcome::finished);
    return exit_code::done;
  } catch (const core::Interrupted& e) {
    std::cerr << "biofsi: " << e.what() << "\n";
    run.close(io::RunOutcome::interrupted, e.what());
    return exit_code::interrupted;
  } catch (const std::runtime_error& e) {
    std::cerr << "biofsi: scene " << scene.file().string() << ": " << e.what() << "\n";
    run.close(io::RunOutcome::unstable, e.what());
    return exit_code::unstable;
  }
}

}  // namespace biofsi::app
