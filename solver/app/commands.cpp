#include "app/commands.hpp"
#include "app/build_info.hpp"

#include <iostream>

#include "app/cilium_scene.hpp"
#include "app/ctc_scene.hpp"
#include "app/describe.hpp"
#include "app/fluid_case.hpp"
#include "app/fluid_scene.hpp"

namespace biofsi::app {

int describe_command(const CommandLine& cl) {
  const io::Scene scene = io::Scene::load(fluid_scene_schema(), cl.scene, cl.overrides);
  describe_case(scene, build_fluid_case(scene), std::cout);
  return exit_code::done;
}

int keys_command() {
  std::cout << "Scene keys of the fluid scene (INI: [section] then key = value; lattice units unless the unit\n"
               "says otherwise; override any with --set section.key=value):\n\n"
            << fluid_scene_schema().help_text();
  return exit_code::done;
}

int cilium_keys_command() {
  std::cout << "Keys of a cilium scene (`biofsi cilium SCENE.ini`; SI units; override with --set key=value):\n\n"
            << cilium_scene_schema().help_text();
  return exit_code::done;
}

int ctc_keys_command() {
  std::cout << "Keys of a ctc scene (`biofsi ctc SCENE.ini`; DPD units of Table 6.1; override with --set key=value):\n\n"
            << ctc_scene_schema().help_text();
  return exit_code::done;
}

int dispatch(const CommandLine& cl) {
  switch (cl.command) {
    case Command::run: return run_command(cl);
    case Command::describe: return describe_command(cl);
    case Command::keys: return keys_command();
    case Command::cilium: return cilium_command(cl);
    case Command::cilium_keys: return cilium_keys_command();
    case Command::ctc: return ctc_command(cl);
    case Command::ctc_describe: return ctc_describe_command(cl);
    case Command::ctc_keys: return ctc_keys_command();
    case Command::version:
      std::cout << "biofsi " << git_revision() << " (" << BIOFSI_BUILD_TYPE << ")\n";
      return exit_code::done;
    case Command::help: std::cout << usage_text(); return exit_code::done;
  }
  return exit_code::failed;
}

}  // namespace biofsi::app
