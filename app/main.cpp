// heavesim: command-line entry point. Dispatches to one function per subcommand.
#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include <boost/program_options/errors.hpp>

#include "app/commands.hpp"
#include "app/common.hpp"
#include "hydro/errors.hpp"
#include "models/input/yaml_input.hpp"
#include "solver/integrator.hpp"

namespace {

struct Command {
  const char* name;
  int (*fn)(int, char**);
  const char* summary;
};

const Command kCommands[] = {
    {"run", heavesim::app::cmdRun, "run the heave compensation rig for a scenario (default: the note's case)"},
    {"rig", heavesim::app::cmdRig, "static analysis of the rig: stiffness along the stroke, geometry calibration"},
    {"simulate", heavesim::app::cmdSimulate, "simulate a multibody model file (default: a demo pendulum)"},
    {"scenario", heavesim::app::cmdScenario, "print the default scenario, or check a scenario file without running it"},
    {"compare", heavesim::app::cmdCompare, "integrator comparison: error vs work for every integrator and tolerance"},
    {"platform", heavesim::app::cmdPlatform, "the floating platform alone: motions, first harmonics, free decay"},
    {"hydro", heavesim::app::cmdHydro, "WAMIT database: radiation state-space fit, frequency-domain RAOs"},
    {"sweep", heavesim::app::cmdSweep, "design study: a grid of scenario values, in parallel, resumable, shardable"},
    {"validate", heavesim::app::cmdValidate, "validation cases against closed forms and the literature"},
    {"dynamics", heavesim::app::cmdDynamics, "evaluate ABA / CRBA / RNEA of a model file at one state (JSON)"},
};

void usage(std::ostream& os) {
  os << "heavesim " << heavesim::app::versionString()
     << " - heave compensation simulator for semi-submersible drilling rigs\n\n"
        "Usage: heavesim <command> [options]   (heavesim <command> --help for details)\n\nCommands:\n";
  for (const Command& c : kCommands) os << "  " << c.name << std::string(12 - std::strlen(c.name), ' ') << c.summary << "\n";
  os << "\nOptions: --help, --version\n"
        "Exit codes: 0 success, 1 internal error, 2 bad input (command line, scenario, data file: nothing run),\n"
        "            3 solver failure (results up to the failure are written), 4 validate: a check failed,\n"
        "            5 output I/O failure (the file is named; no summary.json claims success),\n"
        "            6 sweep: every case failed, 7 run --strict: status not ok (warnings or failed checks,\n"
        "            summary.json warnings), 130 sweep interrupted (rerun to resume)\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace heavesim::app;
  if (const char* parent = std::getenv("HEAVESIM_SWEEP_PARENT")) {
    // a sweep's case run: ends when the sweep ends, however it ends (sweep_process.cpp)
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (std::to_string(getppid()) != parent) return kInterrupted;  // the sweep died before prctl
  }
  if (argc < 2) {
    usage(std::cerr);
    return kBadInput;
  }
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    usage(std::cout);
    return kOk;
  }
  if (cmd == "--version") {
    std::cout << "heavesim " << versionString() << "\n";
    return kOk;
  }
  for (const Command& c : kCommands) {
    if (cmd != c.name) continue;
    try {
      return c.fn(argc - 1, argv + 1);
    } catch (const UsageError& e) {
      std::cerr << "heavesim " << cmd << ": " << e.what() << "\n(see heavesim " << cmd << " --help)\n";
      return kBadInput;
    } catch (const boost::program_options::error& e) {
      std::cerr << "heavesim " << cmd << ": " << e.what() << "\n(see heavesim " << cmd << " --help)\n";
      return kBadInput;
    } catch (const heavesim::InputError& e) {
      std::cerr << e.what() << "\n";
      return kBadInput;
    } catch (const heavesim::HydroInputError& e) {
      std::cerr << e.what() << "\n";
      return kBadInput;
    } catch (const OutputError& e) {
      std::cerr << "heavesim " << cmd << ": " << e.what() << "\n";
      return kOutputFailure;
    } catch (const heavesim::IntegrationError& e) {
      std::cerr << "heavesim " << cmd << ": " << e.what() << "\n";
      return kSolverFailure;
    } catch (const std::exception& e) {
      std::cerr << "heavesim " << cmd << ": internal error: " << e.what() << "\n";
      return kInternalError;
    }
  }
  std::cerr << "heavesim: unknown command '" << cmd << "'\n\n";
  usage(std::cerr);
  return kBadInput;
}
