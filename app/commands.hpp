// The heavesim subcommands; each takes argv with argv[0] = the subcommand's name.
#pragma once

namespace heavesim::app {

int cmdDynamics(int argc, char** argv);
int cmdRun(int argc, char** argv);
int cmdRig(int argc, char** argv);
int cmdSimulate(int argc, char** argv);
int cmdSweep(int argc, char** argv);
int cmdValidate(int argc, char** argv);
int cmdCompare(int argc, char** argv);
int cmdScenario(int argc, char** argv);
int cmdHydro(int argc, char** argv);
int hydroHull(int argc, char** argv);  ///< heavesim hydro hull (cmd_hull.cpp)

}  // namespace heavesim::app
