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

#include "hydro/bem/panel_mesh.hpp"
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

/// A .gdf file read into the panel solver's mesh (see bem::PanelMesh).
struct GdfMesh {
  std::string title;            ///< first line of the file
  double ulen = 1.0;            ///< ULEN, m (vertices are already scaled by it)
  double grav = 9.80665;        ///< GRAV, m/s^2 (as written; not used for scaling)
  bem::PanelMesh mesh;          ///< body panels (file order), then the lid panels (file order)
  std::vector<int> file_panel;  ///< per mesh panel: its 1-based panel number in the file
  std::vector<int> file_line;   ///< per mesh panel: the line of its first vertex
};

/// Reads a WAMIT low-order .gdf file (title, ULEN GRAV, ISX ISY, NPAN, 4 vertex lines per panel;
/// extra tokens after x y z are ignored; an optional NPAND = 0 line). Vertices are scaled by ULEN.
/// A panel with two consecutive coincident vertices (|dv| <= 1e-9 ULEN) is a triangle (nvert = 3).
/// Panels whose vertices all lie in z = 0 are the irregular-frequency lid (WAMIT IRR = 1 keeps
/// them in the same file): flagged lid, oriented with the normal up, and moved after the body
/// panels. The panels are NOT mirrored over ISX/ISY and NOT checked: see checkPanelMesh().
GdfMesh readGdfPanels(const std::string& path);

/// Reads a .gdf as a triangle mesh (readGdfPanels + toTriMesh): the panels expanded over the
/// symmetry planes (mirrored panels re-oriented so normals stay outward), each quad split into
/// two triangles (0,1,2) and (0,2,3), degenerate triangles dropped. Lid panels are dropped
/// unless keep_lid is set.
TriMesh readGdf(const std::string& path, bool keep_lid = false);

/// Writes the panel mesh as a WAMIT low-order .gdf (ULEN = 1 with vertices in m; triangles as
/// quads with the last vertex repeated; lid panels after the body panels, as WAMIT's IRR = 1
/// expects them in the same file). Written to a temporary file beside `path` and renamed, so a
/// failure leaves nothing half-written. Throws HydroInputError(path, 0, "file", ...) on I/O errors.
void writeGdf(const std::string& path, const bem::PanelMesh& mesh, const std::string& title, double grav = 9.80665);

/// WAMIT writers (the inverses of the readers above, same nondimensionalisation): `.1` with the
/// PER = -1 (omega = 0) rows when has_A0, the PER = 0 (omega = infinity) rows when has_A_inf,
/// then the periods in decreasing order (increasing omega); `.3` per period, heading and mode
/// with modulus, phase (deg), real and imaginary parts; `.hst` all 36 rows. Only the (i, j) pairs
/// (modes i) that are nonzero somewhere are written (the readers take absent pairs as zero).
/// Atomic as writeGdf.
void writeWamit1(const std::string& path, const WamitRadiation& rad, const WamitUnits& units = {});
void writeWamit3(const std::string& path, const WamitExcitation& exc, const WamitUnits& units = {});
void writeWamitHst(const std::string& path, const Mat6& C, const WamitUnits& units = {});

}  // namespace heavesim
