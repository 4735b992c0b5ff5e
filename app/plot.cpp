#include "app/plot.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

namespace fs = std::filesystem;

namespace heavesim::app {

namespace {
std::vector<std::string> header(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> cols;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cols.push_back(c);
  return cols;
}
int columnOf(const std::vector<std::string>& cols, const std::string& name) {
  for (size_t k = 0; k < cols.size(); ++k)
    if (cols[k] == name) return static_cast<int>(k) + 1;
  return 0;
}
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'' ? std::string("''") : std::string(1, c));
  return q + "'";
}
}  // namespace

bool gnuplotAvailable() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

bool renderPlot(const fs::path& csv, const PlotSpec& spec, const fs::path& stem, std::string& message) {
  if (!gnuplotAvailable()) {
    message = "gnuplot not found: plots skipped (install the Debian package gnuplot-nox, or pass --no-plots)";
    return false;
  }
  const auto cols = header(csv);
  const int xc = columnOf(cols, spec.x_column);
  if (!xc) {
    message = "plot '" + spec.title + "': no column '" + spec.x_column + "' in " + csv.string();
    return false;
  }
  std::ostringstream plot;
  bool any = false;
  for (const auto& y : spec.y_columns) {
    const int yc = columnOf(cols, y);
    if (!yc) continue;
    plot << (any ? ", " : "plot ") << quoted(csv.string()) << " using " << xc << ":" << yc << " with "
         << (spec.points ? "linespoints pt 7" : "lines") << " lw 1.5 title " << quoted(y);
    any = true;
  }
  if (!any) {
    message = "plot '" + spec.title + "': none of its columns is in " + csv.string();
    return false;
  }
  const fs::path script = stem.string() + ".gp";
  for (const char* ext : {"png", "svg"}) {
    const std::string out = stem.string() + "." + ext;
    const std::string tmp = out + ".tmp";
    std::ofstream gp(script);
    gp << "set datafile separator ','\nset key autotitle columnhead\nset grid\nset key below\n"
       << (std::string(ext) == "png" ? "set terminal pngcairo size 1000,600\n" : "set terminal svg size 1000,600\n")
       << "set output " << quoted(tmp) << "\nset title " << quoted(spec.title) << " noenhanced\nset xlabel "
       << quoted(spec.xlabel) << " noenhanced\nset ylabel " << quoted(spec.ylabel) << " noenhanced\nset key noenhanced\n"
       << plot.str() << "\nunset output\n";
    gp.close();
    const std::string cmd = "gnuplot " + quoted(script.string()) + " > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) {
      std::error_code ec;
      fs::remove(tmp, ec);
      message = "gnuplot failed on " + script.string();
      return false;
    }
    fs::rename(tmp, out);
  }
  std::error_code ec;
  fs::remove(script, ec);
  return true;
}

}  // namespace heavesim::app
