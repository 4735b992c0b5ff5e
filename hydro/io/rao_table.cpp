#include "hydro/io/rao_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "hydro/errors.hpp"

namespace heavesim {

namespace {
const char* kDof[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
std::string ampColumn(int i) { return std::string(kDof[i]) + (i < 3 ? "_amp_m_per_m" : "_amp_rad_per_m"); }
std::string phaseColumn(int i) { return std::string(kDof[i]) + "_phase_rad"; }

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, ',')) {
    const auto a = cell.find_first_not_of(" \t"), b = cell.find_last_not_of(" \t");
    out.push_back(a == std::string::npos ? std::string() : cell.substr(a, b - a + 1));
  }
  return out;
}
}  // namespace

std::string raoTableCsv(const RaoTable& t) {
  std::ostringstream os;
  os << "period_s,omega_rad_s";
  for (int i = 0; i < 6; ++i) os << "," << ampColumn(i) << "," << phaseColumn(i);
  os << "\n";
  char buf[64];
  for (std::size_t k = 0; k < t.period.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.10g,%.10g", t.period[k], 2.0 * std::numbers::pi / t.period[k]);
    os << buf;
    for (int i = 0; i < 6; ++i) {
      std::snprintf(buf, sizeof buf, ",%.10g,%.10g", t.amplitude[k](i), t.phase[k](i));
      os << buf;
    }
    os << "\n";
  }
  return os.str();
}

RaoTable readRaoTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw HydroInputError(path, 0, "file", "cannot open for reading");
  std::string line;
  int ln = 0;
  auto next = [&]() {
    while (std::getline(in, line)) {
      ++ln;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.find_first_not_of(" \t") != std::string::npos) return true;
    }
    return false;
  };
  if (!next()) throw HydroInputError(path, 1, "header", "file is empty");
  const std::vector<std::string> header = splitCsv(line);
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw HydroInputError(path, ln, name, "column missing from the header");
    return static_cast<int>(it - header.begin());
  };
  const int c_period = column("period_s");
  int c_amp[6], c_phase[6];
  for (int i = 0; i < 6; ++i) {
    c_amp[i] = column(ampColumn(i));
    c_phase[i] = column(phaseColumn(i));
  }
  std::map<double, std::pair<Vec6, Vec6>> rows;
  while (next()) {
    const std::vector<std::string> cells = splitCsv(line);
    if (cells.size() != header.size())
      throw HydroInputError(path, ln, "columns",
                            "expected " + std::to_string(header.size()) + " cells, found " + std::to_string(cells.size()));
    auto number = [&](int c) {
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0' || !std::isfinite(v))
        throw HydroInputError(path, ln, header[c], "'" + cells[c] + "' is not a finite number");
      return v;
    };
    const double T = number(c_period);
    if (!(T > 0.0)) throw HydroInputError(path, ln, "period_s", "must be positive");
    Vec6 amp, ph;
    for (int i = 0; i < 6; ++i) {
      amp(i) = number(c_amp[i]);
      ph(i) = number(c_phase[i]);
      if (amp(i) < 0.0) throw HydroInputError(path, ln, header[c_amp[i]], "amplitude must be >= 0");
    }
    if (!rows.emplace(T, std::make_pair(amp, ph)).second)
      throw HydroInputError(path, ln, "period_s", "period " + cells[c_period] + " s appears twice");
  }
  if (rows.empty()) throw HydroInputError(path, ln, "period_s", "no data rows");
  RaoTable t;
  for (const auto& [T, ap] : rows) {
    t.period.push_back(T);
    t.amplitude.push_back(ap.first);
    t.phase.push_back(ap.second);
  }
  return t;
}

}  // namespace heavesim
