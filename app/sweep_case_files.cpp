#include "app/sweep_case_files.hpp"

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "app/common.hpp"

namespace fs = std::filesystem;

namespace heavesim::app {

std::string caseName(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "case_%05d", index);
  return buf;
}

fs::path caseDirectory(const fs::path& sweep_dir, int index) { return sweep_dir / "cases" / caseName(index); }

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in, nullptr, false);
}

void writeTextAtomic(const fs::path& p, const std::string& text) {
  AtomicFile f(p);
  f.stream() << text;
  f.commit();
}

std::string jsonScalar(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) {
    std::ostringstream o;
    o << std::setprecision(17) << v.get<double>();
    return o.str();
  }
  return v.dump();
}

}  // namespace heavesim::app
