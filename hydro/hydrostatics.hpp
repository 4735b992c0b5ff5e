// Hydrostatic force models: linear (restoring matrix) and nonlinear (pressure over a panel
// mesh clipped at the free surface at the instantaneous pose).
#pragma once

#include "hydro/mesh.hpp"
#include "hydro/waves.hpp"

namespace heavesim {

/// Linear hydrostatics (WAMIT order, world axes, about the displaced reference point):
/// F = rho g V e_heave - C_buoyancy eta, for eta = [x, y, z, roll, pitch, yaw] of the reference
/// point. Gravity is NOT included (the multibody model applies the weight, whose moment arm
/// gives the -m g z_G terms); see gravityRestoring() for the frequency-domain equivalent.
Vec6 linearHydrostatics(const Mat6& C_buoyancy, double displaced_volume, double rho, double g, const Vec6& eta);

/// Linear hydrostatics of a wetted-surface panel mesh (symmetry expanded), as WAMIT reports them.
struct MeshHydrostatics {
  SurfaceIntegrals integrals;            ///< VOLX, VOLY, VOLZ, waterplane moments (mesh.hpp)
  double volume = 0.0;                   ///< displaced volume VOLZ, m^3
  Vec3 centre_of_buoyancy = Vec3::Zero();  ///< int x dV / VOLZ, m
  /// Restoring matrix (WAMIT order, about the origin on the still-water plane), N/m, N, N m:
  /// C33 = rho g A_wp, C34 = C43 = rho g int y dA, C35 = C53 = -rho g int x dA,
  /// C44 = rho g (int y^2 dA + V z_B) - m g z_G, C55 = rho g (int x^2 dA + V z_B) - m g z_G,
  /// C45 = C54 = -rho g int x y dA, C46 = -rho g V x_B + m g x_G, C56 = -rho g V y_B + m g y_G
  /// (WAMIT manual, section 3.1; C64, C65 are zero). With mass = 0 this is the .hst matrix of a
  /// run with the centre of gravity at the origin (buoyancy and waterplane terms only).
  Mat6 C = Mat6::Zero();
};
MeshHydrostatics meshHydrostatics(const TriMesh& wetted, double rho, double g, double mass = 0.0,
                                  const Vec3& r_G = Vec3::Zero());

struct HydrostaticLoad {
  Vec3 force = Vec3::Zero();   ///< N, world axes
  Vec3 moment = Vec3::Zero();  ///< N m, world axes, about the body origin X_world_body.p
  double wetted_area = 0.0;    ///< m^2
};

/// Integrates p = rho g (zeta - z) over the parts of the (closed, outward-oriented) mesh below
/// the water surface zeta, for the mesh placed at X_world_body. zeta = 0 (still water) or,
/// when `waves` is given, the incident-wave elevation at each vertex at time t (the clip line
/// is linear along each edge). Each triangle is clipped exactly against the linear zeta - z;
/// force and moment are exact for the linear pressure on the clipped pieces (centroid and
/// edge-midpoint rules). No allocation.
HydrostaticLoad nonlinearHydrostatics(const TriMesh& mesh_body, const SE3& X_world_body, double rho, double g,
                                      const WaveField* waves = nullptr, double t = 0.0);

}  // namespace heavesim
