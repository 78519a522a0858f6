#include "app/commands.hpp"
#include "app/build_info.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <boost/program_options/parsers.hpp>

#include "app/cilium_scene.hpp"
#include "app/ctc_scene.hpp"
#include "app/describe.hpp"
#include "app/fluid_case.hpp"
#include "app/fluid_scene.hpp"

namespace biofsi::app {

namespace {

// The keys a scene file sets, read without a schema: only to tell the three kinds apart (an
// unreadable or malformed file gives none, and the fluid schema's load then says why).
std::vector<std::string> keys_in(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> keys;
  if (!in) return keys;
  try {
    const auto parsed = boost::program_options::parse_config_file(in, boost::program_options::options_description(),
                                                                  /*allow_unregistered=*/true);
    for (const auto& option : parsed.options) keys.push_back(option.string_key);
  } catch (const boost::program_options::error&) {
  }
  return keys;
}

std::size_t declared_count(const io::SceneSchema& schema, const std::vector<std::string>& keys) {
  std::size_t n = 0;
  for (const auto& key : keys) n += schema.find(key) != nullptr;
  return n;
}

}  // namespace

// `describe` takes any scene kind: the schema that declares most of the file's keys wins (the
// fluid scene on a tie), so a cilium scene gets its plan line and a ctc scene ctc-describe.
int describe_command(const CommandLine& cl) {
  const auto keys = keys_in(cl.scene);
  const std::size_t fluid = declared_count(fluid_scene_schema(), keys),
                    cilium = declared_count(cilium_scene_schema(), keys),
                    ctc = declared_count(ctc_scene_schema(), keys);
  if (cilium > fluid && cilium >= ctc) {
    CommandLine plan = cl;
    plan.plan = true;
    return cilium_command(plan);
  }
  if (ctc > fluid && ctc > cilium) return ctc_describe_command(cl);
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
  std::cout
      << "Keys of a ctc scene (`biofsi ctc SCENE.ini`; DPD units of Table 6.1; override with --set key=value):\n\n"
      << ctc_scene_schema().help_text();
  return exit_code::done;
}

int dispatch(const CommandLine& cl) {
  switch (cl.command) {
  case Command::run:
    return run_command(cl);
  case Command::describe:
    return describe_command(cl);
  case Command::keys:
    return keys_command();
  case Command::cilium:
    return cilium_command(cl);
  case Command::cilium_keys:
    return cilium_keys_command();
  case Command::ctc:
    return ctc_command(cl);
  case Command::ctc_describe:
    return ctc_describe_command(cl);
  case Command::ctc_keys:
    return ctc_keys_command();
  case Command::version:
    std::cout << "biofsi " << git_revision() << " (" << BIOFSI_BUILD_TYPE << ")\n";
    return exit_code::done;
  case Command::help:
    std::cout << usage_text();
    return exit_code::done;
  }
  return exit_code::failed;
}

}  // namespace biofsi::app
