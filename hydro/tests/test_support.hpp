// Helpers for hydro unit tests: shipped data paths and temporary files.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <unistd.h>

#include "hydro/errors.hpp"

namespace heavesim::test {

inline std::string sourceDir() {
  const char* s = std::getenv("HEAVESIM_SOURCE_DIR");
  return s ? s : ".";
}
inline std::string volturnus(const std::string& file) { return sourceDir() + "/hydro/data/volturnus_s/" + file; }
inline std::string volturnus1() { return volturnus("IEA-15-240-RWT-UMaineSemi.1"); }

/// Writes `text` to a fresh file in a per-process temporary directory and returns its path.
inline std::string writeTemp(const std::string& name, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("heavesim_hydro_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

/// Expects a HydroInputError whose message contains every fragment.
template <class F>
void expectError(F&& f, const std::vector<std::string>& fragments) {
  try {
    f();
    FAIL() << "no HydroInputError thrown";
  } catch (const HydroInputError& e) {
    for (const auto& frag : fragments) EXPECT_NE(std::string(e.what()).find(frag), std::string::npos) << e.what();
  }
}

}  // namespace heavesim::test
