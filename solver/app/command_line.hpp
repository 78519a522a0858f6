#pragma once
// The biofsi command line (Boost.Program_options):
//   biofsi run SCENE.ini [--set key=value ...] [--results DIR] [--run-id ID]
//   biofsi describe SCENE.ini [--set key=value ...]
//   biofsi keys
//   biofsi cilium SCENE.ini [--set key=value ...] [--results DIR] [--run-id ID]
//   biofsi cilium --resume RUN_DIR [--set run.key=value ...]
//   biofsi cilium SCENE.ini --from RUN_DIR [--set key=value ...] [--results DIR] [--run-id ID]
//   biofsi cilium SCENE.ini --plan [--set key=value ...]
//   biofsi cilium-keys
//   biofsi ctc SCENE.ini [--set key=value ...] [--results DIR] [--run-id ID]
//   biofsi ctc --resume RUN_DIR [--set run.checkpoint_every=N]
//   biofsi ctc-describe SCENE.ini [--set key=value ...]
//   biofsi ctc-keys
//   biofsi help | --help | --version
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace biofsi::app {

enum class Command { run, describe, keys, cilium, cilium_keys, ctc, ctc_describe, ctc_keys, help, version };

struct CommandLine {
  Command command = Command::help;
  std::filesystem::path scene;
  std::vector<std::string> overrides;  // --set key=value, in order
  std::filesystem::path results = "results";
  std::optional<std::string> run_id;
  std::optional<std::filesystem::path> resume;  // biofsi cilium|ctc --resume RUN_DIR
  std::optional<std::filesystem::path> from;    // biofsi cilium --from RUN_DIR (a warm start)
  bool plan = false;                            // biofsi cilium --plan: print the cost, run nothing
};

// A malformed command line: the message says what is wrong.
class UsageError : public std::runtime_error {
public:
  explicit UsageError(const std::string& message) : std::runtime_error(message) {}
};

CommandLine parse_command_line(int argc, const char* const argv[]);
std::string usage_text();

}  // namespace biofsi::app
