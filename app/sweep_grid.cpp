#include "app/sweep_grid.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "app/common.hpp"

namespace heavesim::app {

namespace {

double parseNumber(const std::string& token, const std::string& option) {
  size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(token, &used);
  } catch (...) {
    used = 0;
  }
  if (used != token.size() || !std::isfinite(x))
    throw UsageError(option + ": expected a number, got '" + token + "'");
  return x;
}

std::string formatValue(double x) {
  std::ostringstream o;
  o << std::setprecision(12) << x;
  return o.str();
}

}  // namespace

std::string trimBlanks(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

SweepParam parseSweepParam(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UsageError("--param: expected PATH=START:STOP:STEP or PATH=V1,V2,..., got '" + text + "'");
  SweepParam p;
  p.path = trimBlanks(text.substr(0, eq));
  const std::string rhs = text.substr(eq + 1);
  const std::string opt = "--param " + p.path;
  if (rhs.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::stringstream ss(rhs);
    for (std::string t; std::getline(ss, t, ':');) parts.push_back(trimBlanks(t));
    if (parts.size() != 3) throw UsageError(opt + ": expected START:STOP:STEP, got '" + rhs + "'");
    const double a = parseNumber(parts[0], opt), b = parseNumber(parts[1], opt), h = parseNumber(parts[2], opt);
    if (!(h > 0.0) || b < a) throw UsageError(opt + ": expected START <= STOP and STEP > 0, got '" + rhs + "'");
    const double steps = std::floor((b - a) / h + 1e-9);  // may be huge: compare before converting
    if (!(steps < 100000.0))
      throw UsageError(opt + ": '" + rhs + "' gives " + formatValue(steps + 1.0) + " values, more than 100000");
    const long n = std::lround(steps);
    for (long k = 0; k <= n; ++k) p.values.push_back(formatValue(a + static_cast<double>(k) * h));
  } else {
    std::stringstream ss(rhs);
    for (std::string t; std::getline(ss, t, ',');) {
      t = trimBlanks(t);
      if (t.empty()) throw UsageError(opt + ": empty value in '" + rhs + "'");
      p.values.push_back(t);
    }
  }
  if (p.values.empty()) throw UsageError(opt + ": no values");
  return p;
}

std::pair<int, int> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  int k = 0, n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    size_t u1 = 0, u2 = 0;
    k = std::stoi(text.substr(0, slash), &u1);
    n = std::stoi(text.substr(slash + 1), &u2);
    if (u1 != slash || u2 != text.size() - slash - 1) throw std::invalid_argument("");
  } catch (...) {
    throw UsageError("--shard: expected K/N (e.g. 2/8), got '" + text + "'");
  }
  if (n < 1 || k < 1 || k > n) throw UsageError("--shard: expected 1 <= K <= N, got '" + text + "'");
  return {k, n};
}

std::vector<SweepCase> sweepGrid(const std::vector<SweepParam>& params) {
  size_t total = 1;
  for (const auto& p : params) total *= p.values.size();
  std::vector<SweepCase> cases(total);
  for (size_t c = 0; c < total; ++c) {
    cases[c].index = static_cast<int>(c);
    size_t rem = c;
    std::vector<std::pair<std::string, std::string>> vals(params.size());
    for (size_t k = params.size(); k-- > 0;) {
      const size_t n = params[k].values.size();
      vals[k] = {params[k].path, params[k].values[rem % n]};
      rem /= n;
    }
    cases[c].values = std::move(vals);
  }
  return cases;
}

}  // namespace heavesim::app
