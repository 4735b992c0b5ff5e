// Linear potential flow in the frequency domain by constant-strength flat panels (hydro/bem).
//
// Formulation (BemOptions::formulation): SOURCE distribution (indirect method) or POTENTIAL (Green's
// theorem, direct method, as WAMIT's low-order ILOWHI = 0; the default), below.
// Source: phi(x) = int_S sigma G dS with the
// free-surface Green function G (green.hpp); the body condition at each panel centroid x_i,
//   -2 pi sigma_i + sum_j sigma_j int_{S_j} dG(x_i, xi)/dn_x dS = V_n,i,
// n out of the body into the fluid. Chosen because the same source distribution, extended over an
// interior free-surface lid L with the extra condition dphi/dz = 0 on L approached from inside the
// body (the interior problem then has no eigenvalues near the irregular frequencies; phi = 0 was
// tried and measured worse, hydro/bem/README.md), is a plain square system; and because it yields velocities directly. The potential on the body,
// phi_i = sum_j S_ij sigma_j, then gives the forces.
// Potential: Green's theorem in the fluid, at each centroid x_i,
//   2 pi phi_i - sum_j phi_j int_{S_j} dG(x_i, xi)/dn_xi dS = -sum_j (dphi/dn)_j int_{S_j} G dS,
// n out of the body; the diffraction problem for the total potential (WAMIT's ISCATT = 0),
// 2 pi phi_T,i - sum_j phi_T,j D_ij = 4 pi phi_I,i. Irregular frequencies (Lee, Newman & Zhu 1996, as
// WAMIT's IRR = 1): a dipole density phi' on the lid panels L (z = 0, normal +z; there dG/dn = K G) in
// the representation, and at each lid centroid the extended equation
//   -4 pi phi'_i - sum_{j in S+L} D_ij phi_j = -sum_j S_ij (dphi/dn)_j   (total potential: = 4 pi phi_I,i),
// i.e. the interior representation Q plus 4 pi phi' vanishes on L; since dQ/dz = K (Q + 4 pi phi') on L
// from below, the interior problem gets dQ/dz = 0 on L (Neumann, no eigenvalues) and Q = 0 on the body:
// Q = 0 inside, phi' = 0 for the exact solution, and phi' -> 0 with K (the lid decouples as K -> 0).
//
// Time dependence exp(-i w t) inside; results are returned in WAMIT's convention (exp(+i w t),
// i.e. excitation = conj of ours): for the wave eta(0, 0, t) = a cos(w t), F(t) = Re(a X e^{i w t}).
// Symmetry (WAMIT ISX/ISY): the mesh holds one half (or quarter); the system splits into 2 (or 4)
// independent systems of the stored size, one per parity class (symmetric/antisymmetric).
#pragma once

#include <complex>
#include <functional>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "hydro/bem/panel_mesh.hpp"

namespace heavesim::bem {

using cdouble = std::complex<double>;
using CVec6 = Eigen::Matrix<cdouble, 6, 1>;

struct BemOptions {
  double rho = 1025.0;         ///< kg/m^3
  double g = 9.80665;          ///< m/s^2
  Vec3 ref = Vec3::Zero();     ///< reference point of the rotational modes, m (on the symmetry planes)
  double depth = std::numeric_limits<double>::infinity();  ///< water depth, m (infinity: deep water)
  bool use_lid = true;         ///< use the mesh's lid panels (irregular-frequency removal)
  int jobs = 1;                ///< threads over frequencies
  /// Linear solver per symmetry class: Auto = GMRES when the right-hand sides are few (6 modes and
  /// fewer than ~n/120 - 3 headings, n the system size), dense LU otherwise; or forced.
  enum class LinearSolver { Auto, LU, GMRES } linear_solver = LinearSolver::Auto;
  /// GMRES: Krylov dimension per cycle and cycles (relative residual 1e-10); a right-hand side not
  /// converged within them is solved by dense LU (counted in BemFrequencyResult::lu_columns).
  int gmres_restart = 60;
  int gmres_cycles = 4;
  /// Green's theorem for the potential (direct, the default: hydro/bem/README.md, "Default") or source
  /// distribution (indirect); both use the mesh's lid panels (if use_lid) for the irregular
  /// frequencies, each by its own extended equation.
  enum class Formulation { Source, Potential } formulation = Formulation::Potential;
};

/// The formulation named `source` or `potential` (the command-line spelling), none for another name.
inline std::optional<BemOptions::Formulation> parseFormulation(std::string_view name) {
  if (name == "source") return BemOptions::Formulation::Source;
  if (name == "potential") return BemOptions::Formulation::Potential;
  return std::nullopt;
}
/// The command-line name of a formulation.
inline const char* formulationName(BemOptions::Formulation f) {
  return f == BemOptions::Formulation::Potential ? "potential" : "source";
}

/// Results at one frequency, dimensional (SI), WAMIT-ordered [x y z roll pitch yaw] about opts.ref.
struct BemFrequencyResult {
  double omega = 0.0;                  ///< rad/s
  Mat6 A = Mat6::Zero();               ///< added mass (kg, kg m, kg m^2)
  Mat6 B = Mat6::Zero();               ///< radiation damping (N s/m, ...)
  std::vector<CVec6> X;                ///< excitation per heading from the diffraction potential, N/m, N m/m
  std::vector<CVec6> X_haskind;        ///< the same by the Haskind relation (radiation potentials)
  double seconds_assembly = 0.0;       ///< wall time of the influence matrices
  double seconds_solve = 0.0;          ///< wall time of the LU factorisations and solves
  double cpu_seconds_assembly = 0.0;   ///< CPU time of the assembly (its thread; finite depth: with the tables)
  double cpu_seconds_solve = 0.0;      ///< CPU time of the solves (its thread)
  int gmres_products = 0;              ///< matrix-vector products of GMRES (all classes and right-hand sides)
  int lu_columns = 0;                  ///< right-hand sides solved by dense LU (GMRES not chosen, or not converged)
};

/// Radiation (six modes) and diffraction (headings in rad, from +x towards +y, direction of
/// propagation as WAMIT's beta) at omega (rad/s) in water of depth opts.depth (finite: the Green
/// function of green_finite.hpp, the incident wave cosh k(z + h) / cosh kh with k tanh kh = w^2 / g).
/// Throws std::invalid_argument for omega <= 0, depth <= 0 or a mesh reaching the sea bed, or a
/// reference point off a symmetry plane.
BemFrequencyResult solveFrequency(const PanelMesh& mesh, double omega, const std::vector<double>& headings,
                                  const BemOptions& opts);

/// Added mass in the limits: zero frequency (dphi/dz = 0 on z = 0, G = 1/r + 1/r') if !infinite,
/// infinite frequency (phi = 0 on z = 0, G = 1/r - 1/r') if infinite. Lid panels are not used.
/// Finite opts.depth h: the sea bed (dphi/dz = 0 on z = -h) by images at every 2mh (solver.cpp,
/// addBedImages). At zero frequency in finite depth a mode with a net flux q_j = int n_j dS (heave:
/// minus the waterplane area) has no limit: A_ij(w) = A0_ij + rho q_i q_j / (2 pi h) ln(1 / (2 k0 h))
/// + o(1) as the wavenumber k0 -> 0; A0 returned is that finite part (each image pair m carries
/// -1/(h |m|)); for modes without flux (surge, sway, yaw) it is the limit itself.
Mat6 limitAddedMass(const PanelMesh& mesh, bool infinite, const BemOptions& opts);

/// Progress of solveFrequencies: index of the frequency done, results so far are valid for it.
using BemProgress = std::function<void(int index, const BemFrequencyResult&)>;

/// solveFrequency over omegas, opts.jobs threads (one frequency per thread at a time, the highest
/// frequencies first: the costliest, so the threads finish together); the callback is called
/// (serialised) as each frequency finishes. Results in the order of omegas.
std::vector<BemFrequencyResult> solveFrequencies(const PanelMesh& mesh, const std::vector<double>& omegas,
                                                 const std::vector<double>& headings, const BemOptions& opts,
                                                 const BemProgress& progress = {});

}  // namespace heavesim::bem
