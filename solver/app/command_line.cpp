#include "app/command_line.hpp"

#include <boost/program_options.hpp>
#include <sstream>

namespace po = boost::program_options;

namespace biofsi::app {
namespace {

struct Subcommand {
  const char* name;
  Command command;
  bool takes_scene, takes_run_options;
};

constexpr Subcommand subcommands[] = {
    {"run", Command::run, true, true},
    {"describe", Command::describe, true, false},
    {"keys", Command::keys, false, false},
    {"help", Command::help, false, false},
    {"cilium", Command::cilium, true, true},
    {"cilium-keys", Command::cilium_keys, false, false},
    {"ctc", Command::ctc, true, true},
    {"ctc-keys", Command::ctc_keys, false, false},
    {"ctc-describe", Command::ctc_describe, true, false},
    {"--help", Command::help, false, false},
    {"-h", Command::help, false, false},
    {"--version", Command::version, false, false},
};

const Subcommand& find_subcommand(const std::string& name) {
  for (const auto& s : subcommands)
    if (name == s.name) return s;
  throw UsageError("unknown command '" + name +
                   "' (expected run, describe, keys, cilium, cilium-keys, ctc, ctc-describe, ctc-keys or help)");
}

po::options_description options_for(const Subcommand& sub) {
  po::options_description o(std::string("biofsi ") + sub.name + " options");
  if (sub.takes_scene)
    o.add_options()("scene", po::value<std::string>(), "scene file (INI)")(
        "set", po::value<std::vector<std::string>>()->composing(), "override one scene key: --set key=value");
  if (sub.command == Command::cilium || sub.command == Command::ctc)
    o.add_options()("resume", po::value<std::string>(), "continue the run in this folder from its last checkpoint");
  if (sub.command == Command::cilium)
    o.add_options()("from", po::value<std::string>(),
                    "warm start: begin from this run's last whole cycle (same case, another resolution or tau)")(
        "plan", "print the run's size and cost (a 'plan:' line) and stop: no run folder is made");
  if (sub.takes_run_options)
    o.add_options()("results", po::value<std::string>()->default_value("results"), "results root folder")(
        "run-id", po::value<std::string>(), "run folder name (default: the start time)");
  return o;
}

CommandLine read_options(const Subcommand& sub, const std::vector<std::string>& args) {
  const po::options_description options = options_for(sub);
  po::positional_options_description positional;
  if (sub.takes_scene) positional.add("scene", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(std::string(sub.name) + ": " + e.what());
  }
  CommandLine cl;
  cl.command = sub.command;
  if (!sub.takes_scene) return cl;
  if (vm.count("resume")) {
    if (vm.count("scene") || vm.count("run-id") || vm.count("from"))
      throw UsageError(std::string(sub.name) + ": --resume RUN_DIR takes its scene, id and start from RUN_DIR");
    cl.resume = vm["resume"].as<std::string>();
    cl.scene = *cl.resume / "scene.ini";
    if (vm.count("set")) cl.overrides = vm["set"].as<std::vector<std::string>>();
    return cl;
  }
  if (!vm.count("scene"))
    throw UsageError(std::string(sub.name) + ": missing the scene file (biofsi " + sub.name + " SCENE.ini)");
  cl.scene = vm["scene"].as<std::string>();
  if (vm.count("set")) cl.overrides = vm["set"].as<std::vector<std::string>>();
  if (vm.count("from")) cl.from = vm["from"].as<std::string>();
  cl.plan = vm.count("plan") > 0;
  if (sub.takes_run_options) {
    cl.results = vm["results"].as<std::string>();
    if (vm.count("run-id")) cl.run_id = vm["run-id"].as<std::string>();
  }
  return cl;
}

}  // namespace

CommandLine parse_command_line(int argc, const char* const argv[]) {
  if (argc < 2) throw UsageError("no command given");
  const Subcommand& sub = find_subcommand(argv[1]);
  return read_options(sub, std::vector<std::string>(argv + 2, argv + argc));
}

std::string usage_text() {
  std::ostringstream s;
  s << "usage:\n"
       "  biofsi run SCENE.ini [--set key=value ...] [--results DIR] [--run-id ID]\n"
       "      run the scene; writes DIR/<scene>/<run-id>/ (DIR defaults to 'results')\n"
       "  biofsi describe SCENE.ini [--set key=value ...]\n"
       "      print the resolved parameters, dimensionless numbers and cost; writes nothing\n"
       "      (a cilium scene: its plan line, as cilium --plan; a ctc scene: as ctc-describe)\n"
       "  biofsi keys\n"
       "      print every scene key with its type, default, unit, range and help\n"
       "  biofsi cilium SCENE.ini [--set key=value ...] [--results DIR] [--run-id ID]\n"
       "      one cilium case (chapters 4-5) run to its periodic state, with the no-cilium reference\n"
       "  biofsi cilium --resume RUN_DIR [--set run.key=value ...]\n"
       "      continue an interrupted cilium run from its last whole-cycle checkpoint (bit for bit)\n"
       "  biofsi cilium SCENE.ini --from RUN_DIR [--set key=value ...] [--results DIR] [--run-id ID]\n"
       "      warm start: the same case at another resolution or tau, from RUN_DIR's last whole cycle\n"
       "  biofsi cilium SCENE.ini --plan [--set key=value ...]\n"
       "      print the run's size and cost in cell updates, and stop (no run folder)\n"
       "  biofsi cilium-keys\n"
       "      print every key of a cilium scene\n"
       "  biofsi ctc SCENE.ini [--set key=value ...] [--results DIR] [--run-id ID]\n"
       "      one chapter-6 case: a tumor cell's transit through the curved or straight vessel (DPD)\n"
       "  biofsi ctc --resume RUN_DIR [--set run.checkpoint_every=N]\n"
       "      continue an interrupted chapter-6 run from its checkpoint (bit for bit)\n"
       "  biofsi ctc-describe SCENE.ini [--set key=value ...]\n"
       "      the case in physical and DPD units (Table 6.1), the fluid viscosity, Re, Mach and time-step checks\n"
       "  biofsi ctc-keys\n"
       "      print every key of a ctc scene\n"
       "  biofsi --version\n"
       "exit codes: 0 done, 1 failed, 2 bad command line or scene, 3 the run became unstable\n";
  return s.str();
}

}  // namespace biofsi::app
