// Runs the heavesim executable for end-to-end tests.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace heavesim::testcli {

struct Result {
  int code;
  std::string output;  // stdout and stderr
};

/// Runs a shell command line (stderr joined to stdout).
inline Result runShell(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = p ? pclose(p) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// Runs `heavesim ARGS`.
inline Result run(const std::string& args) { return runShell(std::string(HEAVESIM_EXE) + " " + args); }

inline std::filesystem::path tempDir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("heavesim_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

}  // namespace heavesim::testcli
