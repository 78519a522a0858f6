#include "app/run_folder.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>

#include "app/build_info.hpp"
#include "app/commands.hpp"

namespace biofsi::app {

io::RunDirectory create_run_directory(const CommandLine& cl, const io::Scene& scene) {
  if (cl.run_id && std::filesystem::exists(cl.results / scene.name() / *cl.run_id))
    throw UsageError("--run-id " + *cl.run_id + ": the run folder " +
                     (cl.results / scene.name() / *cl.run_id).string() +
                     " exists already (choose another id or remove it)");
  try {
    return io::RunDirectory::create(cl.results, scene, {git_revision(), BIOFSI_BUILD_TYPE, 0}, cl.run_id);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());  // names the run id or the results folder
  }
}

}  // namespace biofsi::app
