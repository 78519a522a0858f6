#pragma once
// The end of every study command (`biofsi cilium`, `biofsi ctc`): run the study into its
// committed run folder and close it as finished (exit 0), or, when the study throws
// std::runtime_error (it went unstable), print one line naming the scene and the cause,
// close the folder as unstable with what was written kept, and exit 3; when it throws
// core::Interrupted (SIGINT/SIGTERM; it closed its outputs first), close it as interrupted
// and exit 4; when a write fails (io::WriteError: a full disk) or a checkpoint changed under
// it (io::CheckpointError), close it as failed with that line and exit 1.
#include <functional>

#include "io/run_directory.hpp"
#include "io/scene.hpp"

namespace biofsi::app {

int run_study_and_close(io::RunDirectory& run, const io::Scene& scene, const std::function<void()>& study);

}  // namespace biofsi::app
