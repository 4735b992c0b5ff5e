// Loop-closure joints: kinematic constraints between two bodies of a tree (a "tree cut").
//
// A closure joint connects a frame J_a fixed on body a (placement X_a_joint) and a frame J_b fixed
// on body b (X_b_joint); either body may be the world (0). The frames must coincide up to the
// joint's free motion:
//   revolute   origins coincide, z axes aligned (rotation about z free)          5 rows
//   prismatic  orientations equal, origin of J_b on the z axis of J_a            5 rows
//   spherical  origins coincide                                                  3 rows
//   fixed      frames coincide                                                   6 rows
//   in-plane   origin of J_b in the x-y plane of J_a (J_b free to slide in that
//              plane and to rotate; e.g. a load hanging along J_a's z axis)      1 row
// Candidate rows (local index): 0..2 translation, 3..5 rotation.
//   translation (revolute, spherical, fixed): world components of p_b - p_a (m)
//   translation (prismatic): x_a . (p_b - p_a), y_a . (p_b - p_a) with the axes of J_a (m)
//   translation (in-plane): z_a . (p_b - p_a) (m)
//   rotation: dot products of frame axes, ~ small rotation angle of J_b relative to J_a about
//             the axes of J_a (rad): x: z_a.y_b (revolute: -y_a.z_b), y: x_a.z_b, z: y_a.x_b.
// For each row: the residual g(q), the Jacobian row G (d g / dt = G v exactly, v the tree's
// velocity coordinates) and the velocity-product term Gdot v (d(G v)/dt = G v' + Gdot v), all
// from the kernel's kinematics (body poses, velocities and bias accelerations), for any tree.
//
// Planar mechanisms modelled in 3D give redundant rows; selectIndependentRows() finds them with a
// column-pivoted QR of G^T and deactivates them (each dropped row is reported by closure and
// row name). The active rows are what the formulations use.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "solver/algorithms.hpp"
#include "solver/model.hpp"

namespace heavesim {

enum class ClosureType { Revolute, Prismatic, Spherical, Fixed, InPlane };
const char* closureTypeName(ClosureType t);

struct LoopClosure {
  std::string name;
  ClosureType type = ClosureType::Revolute;
  int body_a = 0;
  SE3 X_a_joint;  ///< frame J_a in body a
  int body_b = 0;
  SE3 X_b_joint;  ///< frame J_b in body b
};

struct ConstraintRow {
  int closure = 0;  ///< index into closures()
  int local = 0;    ///< 0..2 translation, 3..5 rotation
  std::string label;
};

class ConstraintSet {
 public:
  /// Validates the closures against the model (body indices, distinct bodies, names);
  /// throws std::invalid_argument naming the closure otherwise. All rows start active.
  ConstraintSet(const Model& model, std::vector<LoopClosure> closures);

  const std::vector<LoopClosure>& closures() const { return closures_; }
  const std::vector<ConstraintRow>& rows() const { return rows_; }  ///< all candidate rows
  int nrows() const { return static_cast<int>(rows_.size()); }
  const std::vector<int>& active() const { return active_; }  ///< indices into rows(), ascending
  int nc() const { return static_cast<int>(active_.size()); }
  /// Replaces the active rows (indices into rows()).
  void setActive(std::vector<int> rows);
  /// "closure 'F23' (revolute): translation along world z"
  std::string describe(int row) const;

 private:
  std::vector<LoopClosure> closures_;
  std::vector<ConstraintRow> rows_;
  std::vector<int> active_;
};

/// Workspace for constraint evaluation, sized once.
struct ConstraintData {
  ConstraintData(const Model& model, const ConstraintSet& set);
  Eigen::VectorXd g_all;      ///< residuals of all rows
  Eigen::MatrixXd G_all;      ///< Jacobian rows of all rows (nrows x nv)
  Eigen::VectorXd bias_all;   ///< Gdot v of all rows
  Eigen::Matrix<double, 6, Eigen::Dynamic> J_a, J_b;  ///< [omega; point velocity] Jacobians (world)
  std::vector<int> all_rows;  ///< 0 .. nrows - 1
};

/// Evaluates all rows. Needs forwardKinematics(q) (residuals, Jacobian) and, for the bias term,
/// forwardKinematics(q, v, 0) (body velocities and velocity-product accelerations in data).
/// Does not allocate.
void evaluateConstraints(const Model& model, const Data& data, const ConstraintSet& set, ConstraintData& cd,
                         bool jacobian, bool bias);

/// The same for the active rows only, straight into g, G and b (active-row order; b only with
/// `bias`, G only with `jacobian`); each row as evaluateConstraints computes it. Does not allocate.
void evaluateActiveConstraints(const Model& model, const Data& data, const ConstraintSet& set, ConstraintData& cd,
                               bool jacobian, bool bias, VecRef g, Eigen::Ref<Eigen::MatrixXd> G, VecRef b);

/// Active rows of an all-rows vector / matrix.
void gatherActive(const ConstraintSet& set, const Eigen::VectorXd& all, VecRef out);
void gatherActive(const ConstraintSet& set, const Eigen::MatrixXd& all, Eigen::Ref<Eigen::MatrixXd> out);

/// World-frame Jacobian of a point fixed on body i: rows 0..2 angular velocity of the body,
/// rows 3..5 velocity of the point (point_world in world coordinates). Needs poses in data.
void pointJacobian(const Model& model, const Data& data, int i, const Vec3& point_world,
                   Eigen::Matrix<double, 6, Eigen::Dynamic>& J);

struct RedundancyReport {
  int rank = 0;
  std::vector<int> dropped;          ///< row indices into rows()
  std::vector<std::string> messages; ///< one per dropped row
};

/// Rank-revealing QR (column pivoting) of G_all^T at the configuration in data (forwardKinematics
/// done): keeps a maximal independent set of rows (those with pivots above rank_tolerance
/// times the largest), deactivates the others, and reports them.
RedundancyReport selectIndependentRows(const Model& model, const Data& data, ConstraintSet& set,
                                       ConstraintData& cd, double rank_tolerance = 1e-9);

struct AssemblyOptions {
  std::vector<int> held;           ///< velocity-coordinate indices held at their given values
  double tolerance = 1e-13;        ///< on max |g| (m or rad) and max |G v| (m/s or rad/s)
  int max_iterations = 50;
  double rank_tolerance = 1e-9;
};

struct AssemblyResult {
  Eigen::VectorXd q, v;
  int iterations = 0;
  double residual = 0.0;           ///< max |g| after assembly
  RedundancyReport redundancy;
};

/// Assembly: Gauss-Newton projection of q_guess onto g(q) = 0 (steps in the velocity space,
/// mapped with integrateConfiguration, the `held` coordinates unchanged), then rank detection
/// (sets the active rows of `set`), then projection of v_guess onto G v = 0 (held velocities
/// unchanged, minimal change of the others). Throws std::runtime_error when the mechanism
/// cannot be assembled (naming the worst closure row and the residual) or the held
/// coordinates make the velocities inconsistent; std::invalid_argument for bad sizes/indices.
AssemblyResult assemble(const Model& model, Data& data, ConstraintSet& set, ConstraintData& cd,
                        const Eigen::VectorXd& q_guess, const Eigen::VectorXd& v_guess,
                        const AssemblyOptions& options = {});

}  // namespace heavesim
