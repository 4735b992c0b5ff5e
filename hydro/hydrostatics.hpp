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
