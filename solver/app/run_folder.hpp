#pragma once
// The run folder of `run`, `cilium` and `ctc`: DIR/<scene>/<run-id>/, created only after the
// scene and its pre-flight passed. A run id that exists already or is not a plain folder name,
// and a results folder that cannot be made, are usage errors (exit 2, nothing left behind).
#include "app/command_line.hpp"
#include "io/run_directory.hpp"
#include "io/scene.hpp"

namespace biofsi::app {

io::RunDirectory create_run_directory(const CommandLine& cl, const io::Scene& scene);

}  // namespace biofsi::app
