// biofsi: runs lattice Boltzmann scenes (see `biofsi --help`).
#include <iostream>
#include <optional>

#include "app/commands.hpp"
#include "core/stop_on_signal.hpp"
#include "io/checkpoint_file.hpp"
#include "io/run_lock.hpp"
#include "io/scene.hpp"

namespace {

bool is_run(biofsi::app::Command c) {
  using biofsi::app::Command;
  return c == Command::run || c == Command::cilium || c == Command::ctc;
}

// The one line of a refusal or stop, and its exit code.
int say(const std::exception& e, int code, const char* tail = "") {
  std::cerr << "biofsi: " << e.what() << tail << "\n";
  return code;
}

int run(const biofsi::app::CommandLine& cl) {
  // A run command owns SIGINT/SIGTERM from its first line of setup to its last write
  // (core/stop_on_signal.hpp); describe, keys and help die on them as usual.
  std::optional<biofsi::core::StopOnSignal> stop;
  if (is_run(cl.command)) stop.emplace();
  using namespace biofsi::app;
  try {
    return dispatch(cl);
  } catch (const biofsi::io::SceneError& e) {
    return say(e, exit_code::bad_input);
  } catch (const biofsi::io::CheckpointError& e) {  // checked before the run folder changes
    return say(e, exit_code::bad_input);
  } catch (const biofsi::io::RunFolderInUse& e) {
    return say(e, exit_code::bad_input);
  } catch (const biofsi::core::Interrupted& e) {  // during setup, before the run folder was touched
    return say(e, exit_code::interrupted, ": nothing written");
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace biofsi::app;
  try {
    return run(parse_command_line(argc, argv));
  } catch (const UsageError& e) {
    return say(e, exit_code::bad_input, " (biofsi --help shows the usage)");
  } catch (const std::exception& e) {
    return say(e, exit_code::failed);
  }
}
