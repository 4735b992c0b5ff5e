// WAMIT writers (.1, .3, .hst, .gdf): the inverses of the readers in wamit.cpp, same
// nondimensionalisation (see wamit.hpp). Each file is written to a temporary beside the target
// and renamed, so a failure leaves nothing half-written.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>
#include <string>

#include "hydro/errors.hpp"
#include "hydro/io/wamit.hpp"

#include <unistd.h>

namespace heavesim {

namespace {

constexpr double kPi = std::numbers::pi;

void writeAtomically(const std::string& path, const std::function<void(std::ostream&)>& body) {
  namespace fs = std::filesystem;
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw HydroInputError(path, 0, "file", "cannot open for writing");
    body(out);
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw HydroInputError(path, 0, "file", "write failed");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw HydroInputError(path, 0, "file", "cannot rename the temporary file into place");
  }
}

std::string fmt(const char* f, auto... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, args...);
  return buf;
}

int rotCount(int i, int j) { return (i > 3 ? 1 : 0) + (j > 3 ? 1 : 0); }

}  // namespace

void writeWamit1(const std::string& path, const WamitRadiation& rad, const WamitUnits& u) {
  if (rad.A.size() != rad.omega.size() || rad.B.size() != rad.omega.size())
    throw HydroInputError(path, 0, "omega", "A, B and omega sizes differ");
  // pairs nonzero at some frequency (WAMIT writes the same pairs for every period)
  bool used[6][6] = {};
  auto mark = [&](const Mat6& M) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) used[i][j] = used[i][j] || M(i, j) != 0.0;
  };
  if (rad.has_A0) mark(rad.A0);
  if (rad.has_A_inf) mark(rad.A_inf);
  for (std::size_t k = 0; k < rad.omega.size(); ++k) {
    if (!(rad.omega[k] > 0.0) || !std::isfinite(rad.omega[k]))
      throw HydroInputError(path, 0, "omega", "frequencies must be positive and finite");
    mark(rad.A[k]);
    mark(rad.B[k]);
  }
  writeAtomically(path, [&](std::ostream& out) {
    auto limit = [&](double per, const Mat6& A) {
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          if (used[i][j])
            out << fmt("%14.6E%6d%6d%14.6E\n", per, i + 1, j + 1, A(i, j) / (u.rho * std::pow(u.ulen, 3 + rotCount(i + 1, j + 1))));
    };
    if (rad.has_A0) limit(-1.0, rad.A0);
    if (rad.has_A_inf) limit(0.0, rad.A_inf);
    for (std::size_t k = 0; k < rad.omega.size(); ++k) {
      const double w = rad.omega[k];
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
          if (!used[i][j]) continue;
          const double s = u.rho * std::pow(u.ulen, 3 + rotCount(i + 1, j + 1));
          out << fmt("%14.6E%6d%6d%14.6E%14.6E\n", 2.0 * kPi / w, i + 1, j + 1, rad.A[k](i, j) / s, rad.B[k](i, j) / (s * w));
        }
    }
  });
}

void writeWamit3(const std::string& path, const WamitExcitation& exc, const WamitUnits& u) {
  const std::size_t nb = exc.heading.size();
  if (exc.X.size() != exc.omega.size() * nb) throw HydroInputError(path, 0, "X", "size is not omegas x headings");
  bool used[6] = {};
  for (const Vec6c& x : exc.X)
    for (int i = 0; i < 6; ++i) used[i] = used[i] || x(i) != Complex(0.0, 0.0);
  writeAtomically(path, [&](std::ostream& out) {
    for (std::size_t k = 0; k < exc.omega.size(); ++k)
      for (std::size_t b = 0; b < nb; ++b)
        for (int i = 0; i < 6; ++i) {
          if (!used[i]) continue;
          const Complex x = exc.X[k * nb + b](i) / (u.rho * u.g * std::pow(u.ulen, 2 + (i >= 3 ? 1 : 0)));
          out << fmt("%14.6E%14.6E%6d%14.6E%14.6E%14.6E%14.6E\n", 2.0 * kPi / exc.omega[k], exc.heading[b] * 180.0 / kPi,
                     i + 1, std::abs(x), std::arg(x) * 180.0 / kPi, x.real(), x.imag());
        }
  });
}

void writeWamitHst(const std::string& path, const Mat6& C, const WamitUnits& u) {
  writeAtomically(path, [&](std::ostream& out) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        out << fmt("%6d%6d%15.6E\n", i + 1, j + 1, C(i, j) / (u.rho * u.g * std::pow(u.ulen, 2 + rotCount(i + 1, j + 1))));
  });
}

void writeGdf(const std::string& path, const bem::PanelMesh& mesh, const std::string& title, double grav) {
  writeAtomically(path, [&](std::ostream& out) {
    out << title << "\n";
    out << fmt("%12.6f %12.6f   ULEN, GRAV\n", 1.0, grav);
    out << fmt("%d %d   ISX, ISY\n", mesh.isx ? 1 : 0, mesh.isy ? 1 : 0);
    out << fmt("%d   NPAN\n", mesh.size());
    for (const bem::Panel& p : mesh.panels)
      for (int v = 0; v < 4; ++v) {
        const Vec3& x = p.v[v < p.nvert ? v : p.nvert - 1];
        out << fmt("%18.10E %18.10E %18.10E\n", x.x(), x.y(), x.z());
      }
  });
}

}  // namespace heavesim
