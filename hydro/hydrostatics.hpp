// Hydrostatic force models: linear (restoring matrix) and nonlinear (pressure over a panel
// mesh clipped at the free surface at the instantaneous pose).
#pragma once

#include <vector>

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

/// The still-water case of nonlinearHydrostatics() for a rigid hull, precomputed: the same
/// force, moment and wetted area (to rounding) at a cost set by the panels the waterline cuts.
///
/// In the body frame the depth below still water is linear, d(r) = -(a . r + o_z) with
/// a = R^T e_z and o_z the height of the body origin, so a wholly submerged panel contributes
///   force  int (a.r + o_z) n dA     = [ an c^T | an ]                (a; o_z)
///   moment int (a.r + o_z) r x n dA = [ -[n]x int r r^T dA | c x an ] (a; o_z)
/// (times rho g; an = area normal, c = centroid): a 6x4 matrix per panel, independent of the
/// pose. The panels are kept in a bounding-volume hierarchy (axis-aligned boxes in the body
/// frame, median splits) whose nodes hold the sums of these matrices over their panels. An
/// evaluation walks the tree: a node whose box lies wholly below the water adds its matrix, one
/// wholly above is skipped, and only the panels of the leaves the waterline crosses are clipped
/// (the cut corner's integrals in closed form). Build once (allocates), evaluate without
/// allocation. The hull moves rigidly, so the incident-wave surface (hydrostatics in waves)
/// cannot use the precomputation: use nonlinearHydrostatics() there.
class HullHydrostatics {
 public:
  HullHydrostatics() = default;
  /// `mesh_body`: closed, outward-oriented; `leaf_size`: panels per leaf of the tree (>= 1).
  explicit HullHydrostatics(const TriMesh& mesh_body, int leaf_size = 4);

  /// Load for the hull at X_world_body in still water (same frames and units as nonlinearHydrostatics).
  HydrostaticLoad load(const SE3& X_world_body, double rho, double g) const;

  /// Work of one evaluation (for benchmarks): tree nodes visited and panels clipped.
  struct Work {
    int nodes_visited = 0;
    int panels_tested = 0;
    int panels_cut = 0;
  };
  Work work(const SE3& X_world_body) const;

  bool empty() const { return panels_.empty(); }
  int panels() const { return static_cast<int>(panels_.size()); }
  int nodes() const { return static_cast<int>(nodes_.size()); }

 private:
  using Moments = Eigen::Matrix<double, 6, 4>;
  struct Panel {
    Vec3 v[3];  ///< vertices, body frame
    Vec3 an;    ///< area normal
    double area;
  };
  struct Node {
    Vec3 centre, half;  ///< bounding box of the node's vertices, body frame
    int skip;           ///< index of the next node after this node's subtree (depth-first order)
    int first, count;   ///< panels [first, first + count)
    bool leaf;
  };
  void build(int first, int count, int leaf_size);
  HydrostaticLoad evaluate(const SE3& X_world_body, double rho_g, Work* work) const;

  std::vector<Panel> panels_;   ///< in tree order
  std::vector<Node> nodes_;     ///< depth-first
  std::vector<Moments> node_moments_;
  std::vector<double> node_area_;
};

}  // namespace heavesim
