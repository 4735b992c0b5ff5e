// The default case runner of a sweep: `heavesim run DIR/scenario.yaml --out DIR` as a child
// process of this executable, its output in DIR/run.log, its exit code and files turned into a
// CaseResult. The child is registered for interrupt forwarding (sweep_interrupt.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/sweep_runner.hpp"

namespace heavesim::app {

/// `self` = path of the heavesim binary; `extra_args` are appended to the run command.
CaseRunner processRunner(const std::filesystem::path& self, const std::vector<std::string>& extra_args);

}  // namespace heavesim::app
