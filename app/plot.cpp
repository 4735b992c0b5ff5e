#include "app/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "models/input/yaml_input.hpp"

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
/// [min, max] of the scaled values of each curve's column, per axis (0: y1, 1: y2).
struct Range {
  double lo = 1e300, hi = -1e300;
  bool positive_only = false;  ///< a log axis: only values > 0 count
  void add(double v) {
    if (std::isfinite(v) && (!positive_only || v > 0.0)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
  /// "[lo:hi]" widened by 8 % of the range (or of the value for a constant) on each side; on a
  /// log scale by a factor 1.5 (positive values only).
  std::string padded(bool log = false) const {
    if (log) {
      double a = lo / 1.5, b = hi * 1.5;
      // a log axis labels its powers of ten: a range inside one decade (e.g. a transfer |H| near
      // 0.033) would carry no label at all, so it is widened to the decade's bounds
      if (a > 0.0 && std::floor(std::log10(a)) == std::floor(std::log10(b))) {
        a = std::pow(10.0, std::floor(std::log10(a)));
        b = std::pow(10.0, std::ceil(std::log10(b)));
      }
      std::ostringstream o;
      o.precision(8);
      o << "[" << a << ":" << b << "]";
      return o.str();
    }
    double r = hi - lo;
    if (!(r > 0.0)) r = std::max(std::abs(hi), 1e-12);
    std::ostringstream o;
    o.precision(8);
    o << "[" << lo - 0.08 * r << ":" << hi + 0.08 * r << "]";
    return o.str();
  }
};

void dataRanges(const fs::path& csv, const std::vector<std::string>& cols, const std::vector<PlotCurve>& curves,
                int x_index, Range ranges[3]) {
  std::vector<std::pair<int, const PlotCurve*>> use;
  for (const PlotCurve& c : curves)
    for (size_t k = 0; k < cols.size(); ++k)
      if (cols[k] == c.column) use.push_back({static_cast<int>(k), &c});
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<double> row;
  while (std::getline(in, line)) {
    row.clear();
    const char* p = line.c_str();
    for (;;) {
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      row.push_back(end == p ? std::nan("") : v);
      p = std::strchr(end, ',');
      if (!p) break;
      ++p;
    }
    for (const auto& [k, c] : use)
      if (k < static_cast<int>(row.size())) ranges[c->y2 ? 1 : 0].add(row[k] * c->scale);
    if (x_index < static_cast<int>(row.size())) ranges[2].add(row[x_index]);
  }
}

std::vector<std::string> splitRow(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  return out;
}

/// The (x, y) rows of a filtered curve, sorted by x, written to `path` (CSV with a header line, as
/// the plot script reads every file).
bool writeFiltered(const fs::path& csv, int xc, int yc, int fc, const std::string& value, const fs::path& path) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::pair<double, double>> pts;
  while (std::getline(in, line)) {
    const auto f = splitRow(line);
    const size_t need = static_cast<size_t>(std::max({xc, yc, fc}));
    if (f.size() < need || f[fc - 1] != value) continue;
    char* e1 = nullptr;
    char* e2 = nullptr;
    const double x = std::strtod(f[xc - 1].c_str(), &e1), y = std::strtod(f[yc - 1].c_str(), &e2);
    if (e1 != f[xc - 1].c_str() && e2 != f[yc - 1].c_str()) pts.push_back({x, y});
  }
  std::sort(pts.begin(), pts.end());
  std::ofstream out(path);
  out.precision(17);
  out << "x,y\n";
  for (const auto& [x, y] : pts) out << x << "," << y << "\n";
  return static_cast<bool>(out);
}

// gnuplot's single-quoted strings double a quote as YAML's do
std::string quoted(const std::string& s) { return yamlQuoted(s); }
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
  bool any = false, y2 = false;
  std::vector<PlotCurve> curves;
  for (const auto& y : spec.y_columns) curves.push_back({y, y, 1.0, false});
  curves.insert(curves.end(), spec.curves.begin(), spec.curves.end());
  std::vector<fs::path> temporaries;
  for (const PlotCurve& c : curves) {
    const int yc = columnOf(cols, c.column);
    if (!yc) continue;
    if (!c.filter_column.empty()) {
      const int fc = columnOf(cols, c.filter_column);
      if (!fc) continue;
      const fs::path dat = stem.string() + ".curve" + std::to_string(temporaries.size()) + ".dat";
      temporaries.push_back(dat);
      if (!writeFiltered(csv, xc, yc, fc, c.filter_value, dat)) continue;
      plot << (any ? ", " : "plot ") << quoted(dat.string()) << " using 1:($2*" << c.scale << ") axes "
           << (c.y2 ? "x1y2" : "x1y1") << " with linespoints pt 7 lw 1.5 title " << quoted(c.title);
      any = true;
      continue;
    }
    plot << (any ? ", " : "plot ") << quoted(csv.string()) << " using " << xc << ":($" << yc << "*" << c.scale
         << ") axes " << (c.y2 ? "x1y2" : "x1y1") << " with " << (spec.points ? "linespoints pt 7" : "lines")
         << (c.y2 ? " lc rgb 'black'" : "") << " lw 1.5 title " << quoted(c.title.empty() ? c.column : c.title);
    any = true;
    y2 = y2 || c.y2;
  }
  for (const PlotLine& l : spec.lines)
    if (any) plot << ", " << l.y << " with lines dt 2 lw 2 lc rgb 'red' title " << quoted(l.title);
  if (!any) {
    message = "plot '" + spec.title + "': none of its columns is in " + csv.string();
    return false;
  }
  Range ranges[3];  // y1, y2, x
  ranges[0].positive_only = spec.log_y;
  ranges[1].positive_only = spec.log_y2;
  dataRanges(csv, cols, curves, xc - 1, ranges);
  for (const PlotLine& l : spec.lines) ranges[0].add(l.y);
  const fs::path script = stem.string() + ".gp";
  for (const char* ext : {"png", "svg"}) {
    const std::string out = stem.string() + "." + ext;
    const std::string tmp = out + ".tmp";
    std::ofstream gp(script);
    gp << "set datafile separator ','\nset key autotitle columnhead\nset grid\nset key below\n"
       << (std::string(ext) == "png" ? "set terminal pngcairo size 1000,600\n" : "set terminal svg size 1000,600\n")
       << "set output " << quoted(tmp) << "\nset title " << quoted(spec.title) << " noenhanced\nset xlabel "
       << quoted(spec.xlabel) << " noenhanced\nset ylabel " << quoted(spec.ylabel) << " noenhanced\nset key noenhanced\n"
       // margins: 8 % of the data range above and below the curves (and reference lines)
       << "set format y '%g'\n" << (spec.log_y ? "set logscale y\n" : "")
       << (!spec.y_range.empty() ? "set yrange " + spec.y_range + "\n"
           : ranges[0].valid()   ? "set yrange " + ranges[0].padded(spec.log_y) + "\n"
                                 : std::string())
       // points (a sweep): a margin on x too, no point on the border; time series span their time
       << (!spec.x_range.empty()                  ? "set xrange " + spec.x_range + "\n"
           : spec.points && ranges[2].valid() ? "set xrange " + ranges[2].padded() + "\n"
                                              : std::string())
       << (y2 ? "set ytics nomirror\nset y2tics\nset format y2 '%g'\n" + std::string(spec.log_y2 ? "set logscale y2\n" : "") +
                    "set y2label " + quoted(spec.y2label) + " noenhanced\n" +
                    (ranges[1].valid() ? "set y2range " + ranges[1].padded(spec.log_y2) + "\n" : std::string())
              : std::string())
       << plot.str() << "\nunset output\n";
    gp.close();
    const std::string cmd = "gnuplot " + quoted(script.string()) + " > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) {
      std::error_code ec;
      fs::remove(tmp, ec);
      for (const fs::path& t : temporaries) fs::remove(t, ec);
      message = "gnuplot failed on " + script.string();
      return false;
    }
    fs::rename(tmp, out);
  }
  std::error_code ec;
  fs::remove(script, ec);
  for (const fs::path& t : temporaries) fs::remove(t, ec);
  return true;
}

}  // namespace heavesim::app
