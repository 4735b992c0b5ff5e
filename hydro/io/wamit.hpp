// Readers for WAMIT numeric output (.1 radiation, .3 excitation, .hst restoring) and the .gdf
// low-order panel file. All throw HydroInputError naming file, line and field.
//
// Nondimensionalisation (WAMIT manual, ch. 4), L = ULEN:
//   .1   A = rho L^k Abar, B = rho omega L^k Bbar, k = 3 + (i>3) + (j>3)
//        PER = -1: omega = 0 (A only), PER = 0: omega = infinity (A only), PER > 0: period, s
//   .3   X = rho g L^m Xbar per unit wave amplitude, m = 2 + (i>3); columns PER BETA I Mod Pha Re Im
//   .hst C = rho g L^k Cbar, k = 2 + (i>3) + (j>3)
// Rows are sparse: (i, j) pairs that are absent are zero. CRLF line ends are accepted.
#pragma once

#include <string>
#include <vector>

#include "hydro/database.hpp"
#include "hydro/mesh.hpp"

namespace heavesim {

struct WamitUnits {
  double rho = 1025.0;  ///< kg/m^3
  double g = 9.80665;   ///< m/s^2
  double ulen = 1.0;    ///< WAMIT length scale ULEN, m
};

struct WamitRadiation {
  std::vector<double> omega;  ///< rad/s, increasing
  std::vector<Mat6> A, B;
  Mat6 A0 = Mat6::Zero(), A_inf = Mat6::Zero();
  bool has_A0 = false, has_A_inf = false;
};

struct WamitExcitation {
  std::vector<double> omega;    ///< rad/s, increasing
  std::vector<double> heading;  ///< rad, increasing
  std::vector<Vec6c> X;         ///< X[k * heading.size() + b]
};

WamitRadiation readWamit1(const std::string& path, const WamitUnits& units = {});
WamitExcitation readWamit3(const std::string& path, const WamitUnits& units = {});
Mat6 readWamitHst(const std::string& path, const WamitUnits& units = {});

/// Loads `<stem>.1` and, beside it, `<stem>.3` and `<stem>.hst` (all three required). The
/// excitation frequencies must equal the radiation frequencies.
HydroDatabase loadWamitDatabase(const std::string& path_1, const WamitUnits& units = {});

/// Reads a WAMIT low-order .gdf file (ULEN, GRAV, ISX, ISY, NPAN, 4 vertices per panel; extra
/// tokens after the 3 coordinates of a vertex line are ignored). Vertices are scaled by ULEN.
/// The mesh is expanded over the symmetry planes (mirrored panels re-oriented so normals stay
/// outward) and each quad is split into two triangles; degenerate triangles are dropped.
/// Panels lying entirely in the plane z = 0 (irregular-frequency lid panels) are dropped unless
/// keep_lid is set.
TriMesh readGdf(const std::string& path, bool keep_lid = false);

}  // namespace heavesim
