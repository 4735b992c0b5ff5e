#include "hydro/io/wamit.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string_view>

#include "hydro/errors.hpp"

namespace heavesim {

namespace {

constexpr double kPi = std::numbers::pi;

// Reads a file line by line, splitting whitespace-separated tokens; strips CR. The file is read
// into memory at once and split in place (no stream per line, no locale call per character: the
// 2 MB VolturnUS-S .3 was 10 % of `heavesim platform`).
class LineReader {
 public:
  explicit LineReader(std::string path) : path_(std::move(path)) {
    std::ifstream in(path_, std::ios::binary | std::ios::ate);
    if (!in) throw HydroInputError(path_, 0, "file", "cannot open for reading");
    const std::streamoff size = in.tellg();
    if (size > 0) {  // one allocation and one read (a stream into a growing string copied it 7 times)
      text_.resize(static_cast<std::size_t>(size));
      in.seekg(0);
      in.read(text_.data(), size);
      text_.resize(static_cast<std::size_t>(in.gcount()));
    } else if (size < 0) {  // not seekable (a pipe): as a stream
      in.clear();
      std::ostringstream all;
      all << in.rdbuf();
      text_ = std::move(all).str();
    }
  }
  // Next non-blank line; false at end of file.
  bool next() {
    std::string_view s;
    while (nextLine(s)) {
      // whitespace-separated tokens (the characters isspace takes in the C locale)
      std::size_t n = 0;
      const char* p = s.data();
      const char* const end = p + s.size();
      while (p != end) {
        while (p != end && space(*p)) ++p;
        const char* b = p;
        while (p != end && !space(*p)) ++p;
        if (p == b) break;
        if (n == tokens_.size()) tokens_.emplace_back();
        tokens_[n++].assign(b, p);
      }
      tokens_.resize(n);
      if (n > 0) return true;
    }
    tokens_.clear();
    return false;
  }
  // Raw next line (may be blank); false at EOF.
  bool nextRaw(std::string& s) {
    std::string_view v;
    if (!nextLine(v)) return false;
    s.assign(v);
    return true;
  }
  const std::vector<std::string>& tokens() const { return tokens_; }
  int line() const { return line_; }
  const std::string& path() const { return path_; }

  [[noreturn]] void fail(const std::string& field, const std::string& msg) const {
    throw HydroInputError(path_, line_, field, msg);
  }
  void expectCount(std::size_t lo, std::size_t hi, const std::string& what) const {
    if (tokens_.size() < lo || tokens_.size() > hi) {
      std::string n = lo == hi ? std::to_string(lo) : std::to_string(lo) + ".." + std::to_string(hi);
      fail("columns", "expected " + n + " columns (" + what + "), found " + std::to_string(tokens_.size()));
    }
  }
  double number(std::size_t k, const std::string& field) const {
    const std::string& token = tokens_.at(k);
    // std::from_chars (correctly rounded, as strtod; no locale, no copy) on the token as written;
    // else with a Fortran double exponent (D, d) as E; strtod for what from_chars leaves (a
    // leading '+', hexadecimal, out of range: overflow is then caught as not finite, underflow
    // gives strtod's denormal or zero as before)
    double v = 0.0;
    std::string fortran;
    const std::string* t = &token;
    auto r = std::from_chars(token.data(), token.data() + token.size(), v);
    if ((r.ec != std::errc() || r.ptr != token.data() + token.size()) && token.find_first_of("Dd") != std::string::npos) {
      fortran = token;
      for (char& c : fortran)
        if (c == 'D' || c == 'd') c = 'E';  // Fortran double exponent
      t = &fortran;
      r = std::from_chars(t->data(), t->data() + t->size(), v);
    }
    const char* e = t->data() + t->size();
    if (r.ec != std::errc() || r.ptr != e) {
      char* end = nullptr;
      v = std::strtod(t->c_str(), &end);
      if (end == t->c_str() || *end != '\0') fail(field, "'" + token + "' is not a number");
    }
    if (!std::isfinite(v)) fail(field, "'" + token + "' is not finite");
    return v;
  }
  int integer(std::size_t k, const std::string& field, int lo, int hi) const {
    const double v = number(k, field);
    if (v != std::floor(v) || v < lo || v > hi)
      fail(field, "'" + tokens_[k] + "' is not an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<int>(v);
  }

 private:
  static bool space(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }  // space, \t \n \v \f \r
  // The next line without its '\n' and a trailing '\r'; false at the end of the text.
  bool nextLine(std::string_view& s) {
    if (pos_ >= text_.size()) return false;
    const std::size_t nl = text_.find('\n', pos_);
    const std::size_t stop = nl == std::string::npos ? text_.size() : nl;
    s = std::string_view(text_).substr(pos_, stop - pos_);
    pos_ = nl == std::string::npos ? text_.size() : nl + 1;
    ++line_;
    if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
    return true;
  }

  std::string path_;
  std::string text_;      // the whole file
  std::size_t pos_ = 0;   // start of the next line in text_
  int line_ = 0;
  std::vector<std::string> tokens_;
};

int rotCount(int i, int j) { return (i > 3 ? 1 : 0) + (j > 3 ? 1 : 0); }

// Period (s) -> omega (rad/s); PER = 0 maps to +inf and PER = -1 to 0 (callers treat those).
double periodToOmega(double per) { return 2.0 * kPi / per; }

void checkPeriod(const LineReader& r, double per) {
  if (!(per > 0.0 || per == 0.0 || per == -1.0))
    r.fail("PER", "period must be > 0, or 0 (infinite frequency) or -1 (zero frequency)");
}

}  // namespace

WamitRadiation readWamit1(const std::string& path, const WamitUnits& u) {
  LineReader r(path);
  // keyed by period, in seconds; duplicates are errors
  std::map<double, std::pair<Mat6, Mat6>> rows;
  std::set<std::array<double, 3>> seen;
  // (I, J) pairs written for each period, and the line of each period's first row: WAMIT writes the
  // same pairs for every period, so a pair missing at one period is a deleted row, not a zero
  std::map<double, std::set<std::pair<int, int>>> pairs;
  std::map<double, int> period_line;
  while (r.next()) {
    const double per = r.number(0, "PER");
    checkPeriod(r, per);
    r.expectCount(per > 0.0 ? 5 : 4, 5, "PER I J Abar [Bbar]");
    const int i = r.integer(1, "I", 1, 6);
    const int j = r.integer(2, "J", 1, 6);
    const double abar = r.number(3, "Abar");
    const double bbar = r.tokens().size() > 4 ? r.number(4, "Bbar") : 0.0;
    if (!seen.insert({per, double(i), double(j)}).second)
      r.fail("I J", "duplicate row for PER " + r.tokens()[0] + " (" + std::to_string(i) + "," + std::to_string(j) + ")");
    const double scale = u.rho * std::pow(u.ulen, 3 + rotCount(i, j));
    auto [it, inserted] = rows.try_emplace(per, Mat6::Zero(), Mat6::Zero());
    it->second.first(i - 1, j - 1) = scale * abar;
    if (!std::isfinite(it->second.first(i - 1, j - 1)))
      r.fail("Abar", "'" + r.tokens()[3] + "' overflows once dimensionalised (rho ULEN^k Abar)");
    if (per > 0.0) {
      it->second.second(i - 1, j - 1) = scale * periodToOmega(per) * bbar;
      if (!std::isfinite(it->second.second(i - 1, j - 1)))
        r.fail("Bbar", "'" + r.tokens()[4] + "' overflows once dimensionalised (rho omega ULEN^k Bbar)");
    }
    pairs[per].insert({i, j});
    period_line.try_emplace(per, r.line());
  }
  // every period must carry the pairs that any period carries
  std::set<std::pair<int, int>> all;
  for (const auto& [per, ps] : pairs) all.insert(ps.begin(), ps.end());
  for (const auto& [per, ps] : pairs) {
    if (ps.size() == all.size()) continue;
    std::pair<int, int> missing{};
    for (const auto& p : all)
      if (!ps.count(p)) {
        missing = p;
        break;
      }
    const std::string what = per == -1.0 ? "PER -1 (zero frequency)" : per == 0.0 ? "PER 0 (infinite frequency)"
                                                                              : "period " + std::to_string(per) + " s";
    throw HydroInputError(path, period_line.at(per), "I J",
                          what + " has no row for (" + std::to_string(missing.first) + "," +
                              std::to_string(missing.second) + ") that other periods have (" +
                              std::to_string(all.size() - ps.size()) +
                              " missing pairs: a deleted or truncated row; write zeros explicitly)");
  }
  WamitRadiation out;
  for (auto it = rows.rbegin(); it != rows.rend(); ++it) {  // decreasing period = increasing omega
    const double per = it->first;
    if (per == -1.0) {
      out.A0 = it->second.first;
      out.has_A0 = true;
    } else if (per == 0.0) {
      out.A_inf = it->second.first;
      out.has_A_inf = true;
    } else {
      out.omega.push_back(periodToOmega(per));
      out.A.push_back(it->second.first);
      out.B.push_back(it->second.second);
    }
  }
  if (out.omega.empty()) throw HydroInputError(path, r.line(), "PER", "no rows with a positive period");
  return out;
}

WamitExcitation readWamit3(const std::string& path, const WamitUnits& u) {
  LineReader r(path);
  struct Entry {
    Vec6c x = Vec6c::Zero();
    int seen = 0;  // bit i - 1: a row for DOF I was read
    int line = 0;  // line of its first row
  };
  std::map<double, std::map<double, Entry>> grid;  // period -> heading (deg) -> X
  Entry* last = nullptr;  // the rows of one (PER, BETA) come together: no look-up for most rows
  double last_per = 0.0, last_beta = 0.0;
  while (r.next()) {
    r.expectCount(7, 7, "PER BETA I Mod Pha Re Im");
    const double per = r.number(0, "PER");
    if (!(per > 0.0)) r.fail("PER", "excitation needs a positive period");
    const double beta = r.number(1, "BETA");
    if (beta < -360.0 || beta > 360.0) r.fail("BETA", "heading must be in -360..360 deg");
    const int i = r.integer(2, "I", 1, 6);
    const double mod = r.number(3, "Mod");
    r.number(4, "Pha");
    const double re = r.number(5, "Re");
    const double im = r.number(6, "Im");
    if (mod < 0.0) r.fail("Mod", "modulus is negative");
    if (std::abs(std::hypot(re, im) - mod) > 1e-3 * mod + 1e-9)
      r.fail("Mod", "modulus differs from |Re + i Im|");
    if (!last || per != last_per || beta != last_beta) {
      auto [it, fresh] = grid[per].try_emplace(beta);
      if (fresh) it->second.line = r.line();
      last = &it->second, last_per = per, last_beta = beta;
    }
    if (last->seen & (1 << (i - 1))) r.fail("I", "duplicate row for this PER, BETA and I");
    last->seen |= 1 << (i - 1);
    const double scale = u.rho * u.g * std::pow(u.ulen, 2 + (i > 3 ? 1 : 0));
    last->x(i - 1) = scale * Complex(re, im);
  }
  if (grid.empty()) throw HydroInputError(path, r.line(), "PER", "no excitation rows");
  WamitExcitation out;
  for (const auto& [beta, e] : grid.begin()->second) out.heading.push_back(beta * kPi / 180.0);
  for (auto it = grid.rbegin(); it != grid.rend(); ++it) {
    if (it->second.size() != out.heading.size())
      throw HydroInputError(path, it->second.begin()->second.line, "BETA",
                            "period " + std::to_string(it->first) + " s has " + std::to_string(it->second.size()) +
                                " headings, period " + std::to_string(grid.begin()->first) + " s has " +
                                std::to_string(out.heading.size()));
    std::size_t b = 0;
    for (const auto& [beta, e] : it->second) {
      if (std::abs(beta * kPi / 180.0 - out.heading[b]) > 1e-12)
        throw HydroInputError(path, e.line, "BETA",
                              "period " + std::to_string(it->first) + " s has heading " + std::to_string(beta) +
                                  " deg that other periods lack");
      out.X.push_back(e.x);
      ++b;
    }
    out.omega.push_back(periodToOmega(it->first));
  }
  return out;
}

Mat6 readWamitHst(const std::string& path, const WamitUnits& u) {
  LineReader r(path);
  Mat6 C = Mat6::Zero();
  std::set<std::pair<int, int>> seen;
  bool explicit_zeros = false;  // WAMIT's full layout: all 36 rows, zeros written
  while (r.next()) {
    r.expectCount(3, 3, "I J Cbar");
    const int i = r.integer(0, "I", 1, 6);
    const int j = r.integer(1, "J", 1, 6);
    const double c = r.number(2, "Cbar");
    if (!seen.insert({i, j}).second) r.fail("I J", "duplicate row");
    explicit_zeros = explicit_zeros || c == 0.0;
    C(i - 1, j - 1) = u.rho * u.g * std::pow(u.ulen, 2 + rotCount(i, j)) * c;
    if (!std::isfinite(C(i - 1, j - 1)))
      r.fail("Cbar", "'" + r.tokens()[2] + "' overflows once dimensionalised (rho g ULEN^k Cbar)");
  }
  if (seen.empty()) throw HydroInputError(path, r.line(), "I J Cbar", "no restoring rows");
  if (explicit_zeros && seen.size() != 36)
    throw HydroInputError(path, r.line(), "I J",
                          "the file writes zeros (WAMIT's full 6x6 layout) but has " + std::to_string(seen.size()) +
                              " of 36 rows: truncated?");
  if (!seen.count({3, 3}))
    throw HydroInputError(path, r.line(), "I J", "no (3,3) row: the heave restoring coefficient is missing");
  return C;
}

HydroDatabase loadWamitDatabase(const std::string& path_1, const WamitUnits& u) {
  namespace fs = std::filesystem;
  const fs::path p1(path_1);
  if (p1.extension() != ".1") throw HydroInputError(path_1, 0, "DATABASE", "expected the path of a WAMIT .1 file");
  fs::path p3 = p1, ph = p1;
  p3.replace_extension(".3");
  ph.replace_extension(".hst");
  const WamitRadiation rad = readWamit1(path_1, u);
  const WamitExcitation exc = readWamit3(p3.string(), u);
  HydroDatabase db;
  db.rho = u.rho;
  db.g = u.g;
  db.omega = rad.omega;
  db.A = rad.A;
  db.B = rad.B;
  db.A0 = rad.A0;
  db.A_inf = rad.A_inf;
  db.has_A0 = rad.has_A0;
  db.has_A_inf = rad.has_A_inf;
  if (!db.has_A_inf)
    throw HydroInputError(path_1, 0, "PER", "no infinite-frequency rows (PER = 0): needed for A_inf");
  if (exc.omega.size() != rad.omega.size())
    throw HydroInputError(p3.string(), 0, "PER",
                          std::to_string(exc.omega.size()) + " periods, the .1 file has " +
                              std::to_string(rad.omega.size()));
  for (std::size_t k = 0; k < exc.omega.size(); ++k)
    if (std::abs(exc.omega[k] - rad.omega[k]) > 1e-9 * rad.omega[k])
      throw HydroInputError(p3.string(), 0, "PER", "period " + std::to_string(2 * kPi / exc.omega[k]) +
                                                       " s is not among the .1 periods");
  db.heading = exc.heading;
  db.X = exc.X;
  db.C_buoyancy = readWamitHst(ph.string(), u);
  db.check();
  return db;
}

GdfMesh readGdfPanels(const std::string& path) {
  LineReader r(path);
  GdfMesh out;
  if (!r.nextRaw(out.title)) throw HydroInputError(path, 1, "header", "file is empty");
  if (!r.next()) r.fail("ULEN GRAV", "missing line");
  if (r.tokens().size() < 2) r.fail("ULEN GRAV", "expected ULEN and GRAV");
  const double ulen = r.number(0, "ULEN");
  if (!(ulen > 0.0)) r.fail("ULEN", "must be positive");
  out.ulen = ulen;
  out.grav = r.number(1, "GRAV");
  if (!(out.grav > 0.0)) r.fail("GRAV", "must be positive");
  if (!r.next()) r.fail("ISX ISY", "missing line");
  if (r.tokens().size() < 2) r.fail("ISX ISY", "expected ISX and ISY");
  out.mesh.isx = r.integer(0, "ISX", 0, 1) == 1;
  out.mesh.isy = r.integer(1, "ISY", 0, 1) == 1;
  if (!r.next()) r.fail("NPAN", "missing line");
  const int npan = r.integer(0, "NPAN", 1, 100000000);
  std::vector<bem::Panel> body, lid;
  std::vector<int> body_no, lid_no, body_line, lid_line;
  // vertices closer than this are one vertex (a triangle written as a quad with a repeated vertex)
  const double merge_tol = 1e-9 * ulen;
  for (int p = 0; p < npan; ++p) {
    std::array<Vec3, 4> q;
    int first_line = 0;
    for (int v = 0; v < 4; ++v) {
      if (!r.next())
        throw HydroInputError(path, r.line(), "vertex",
                              "file ends in panel " + std::to_string(p + 1) + " of NPAN = " + std::to_string(npan));
      if (r.tokens().size() < 3)
        r.fail("vertex", "panel " + std::to_string(p + 1) + " vertex " + std::to_string(v + 1) +
                             ": expected x y z");
      if (v == 0) first_line = r.line();
      q[v] = ulen * Vec3(r.number(0, "x"), r.number(1, "y"), r.number(2, "z"));
    }
    bem::Panel panel;
    panel.nvert = 0;
    for (int v = 0; v < 4; ++v)
      if (panel.nvert == 0 || (q[v] - panel.v[panel.nvert - 1]).norm() > merge_tol) panel.v[panel.nvert++] = q[v];
    if (panel.nvert > 1 && (panel.v[panel.nvert - 1] - panel.v[0]).norm() <= merge_tol) --panel.nvert;
    if (panel.nvert < 3) {  // degenerate: kept as written, refused by checkPanelMesh
      panel.nvert = 4;
      panel.v = q;
    }
    bem::finishPanel(panel);
    bool is_lid = true;
    for (int v = 0; v < panel.nvert; ++v) is_lid = is_lid && std::abs(panel.v[v].z()) <= merge_tol;
    if (is_lid && panel.area > 0.0) {
      panel.lid = true;
      if (panel.normal.z() < 0.0) {  // lid normals up (bem::Panel convention)
        std::reverse(panel.v.begin(), panel.v.begin() + panel.nvert);
        bem::finishPanel(panel);
      }
      lid.push_back(panel);
      lid_no.push_back(p + 1);
      lid_line.push_back(first_line);
    } else {
      body.push_back(panel);
      body_no.push_back(p + 1);
      body_line.push_back(first_line);
    }
  }
  // an optional NPAND line (number of dipole panels) may follow
  if (r.next()) {
    const auto& t = r.tokens();
    if (t.size() == 1 || (t.size() >= 2 && t[1] == "NPAND")) {
      if (r.integer(0, "NPAND", 0, 100000000) != 0) r.fail("NPAND", "dipole panels are not supported");
      if (r.next()) r.fail("NPAND", "unexpected line after NPAND");
    } else {
      r.fail("NPAN", "more vertex lines than NPAN = " + std::to_string(npan) + " panels");
    }
  }
  out.mesh.panels = std::move(body);
  out.mesh.panels.insert(out.mesh.panels.end(), lid.begin(), lid.end());
  out.file_panel = std::move(body_no);
  out.file_panel.insert(out.file_panel.end(), lid_no.begin(), lid_no.end());
  out.file_line = std::move(body_line);
  out.file_line.insert(out.file_line.end(), lid_line.begin(), lid_line.end());
  return out;
}

TriMesh readGdf(const std::string& path, bool keep_lid) {
  return toTriMesh(readGdfPanels(path).mesh, keep_lid);
}

}  // namespace heavesim
