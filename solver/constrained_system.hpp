// A multibody tree with loop closures, in two formulations:
//   ConstrainedOde  x = (q, v) for CVODE / RK4: at each right-hand side the accelerations and
//                   multipliers solve [M G^T; G 0] [v'; lambda] = [f; -Gdot v - 2 a G v - b^2 g]
//                   (Baumgarte stabilisation with rates a, b in 1/s; a = b = 0: none).
//   ConstrainedDae  y = (q, v, e, lambda, mu) for IDA, stabilised index 2 (Gear-Gupta-Leimkuhler):
//                     q' = qdot(q, v + G^T mu),  M v' = f - G^T lambda,  e' = r(t, q, v, e),
//                     G v = 0,  g(q) = 0;
//                   e: the optional non-mechanical differential states of an ExtraStates
//                   (controller, radiation, ... states; none by default).
// Sign convention (both): M v' = f - G^T lambda, f = applied generalised forces minus the bias
// forces C(q, v) (+ gravity). Nothing allocates on the right-hand-side / residual path.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include "solver/algorithms.hpp"
#include "solver/constraints.hpp"
#include "solver/dae.hpp"
#include "solver/integrator.hpp"

namespace heavesim {

/// A force element acting on the tree. Called with forwardKinematics(q, v) done in `data`:
/// add generalised forces to `tau` (size nv) and body-frame wrenches (about the body origin)
/// to `f_ext` (one per body). Must not allocate and must keep no history.
class AppliedForces {
 public:
  virtual ~AppliedForces() = default;
  virtual void apply(double t, const Model& model, const Data& data, const ConstVecRef& q, const ConstVecRef& v,
                     VecRef tau, Force* f_ext) const = 0;
};

/// Non-mechanical differential states e coupled to a ConstrainedMultibody (controller states,
/// radiation states, ...) together with the time-dependent inputs of its force elements (e.g. a
/// prescribed base acceleration): the one function both an ODE form (x = (q, v, e)) and the DAE
/// form (ConstrainedDae) evaluate before the multibody dynamics at the same (t, q, v).
class ExtraStates {
 public:
  virtual ~ExtraStates() = default;
  virtual int size() const = 0;
  /// At (t, q, v, e): sets the inputs of the force elements and of the multibody Data (e.g.
  /// Data::base_acceleration) for the evaluation that follows at the same (t, q, v), and writes
  /// e' = r(t, q, v, e) into e_rate. Called before that evaluation (the kinematics in Data are not
  /// those of q). Must not allocate and keep no history. May throw.
  virtual void evaluate(double t, const ConstVecRef& q, const ConstVecRef& v, const double* e, double* e_rate) = 0;
  /// After that evaluation at the same (t, q, v), with its accelerations vdot (ODE: the solved
  /// ones; DAE: the trial v'): corrects e_rate where the rates depend on the accelerations (e.g.
  /// a measured acceleration fed forward into a controller whose output is itself a state, so
  /// there is no algebraic loop) and releases what evaluate() bound for the force elements.
  /// Default: nothing.
  virtual void finish(double /*t*/, const ConstVecRef& /*q*/, const ConstVecRef& /*v*/, const ConstVecRef& /*vdot*/,
                      const double* /*e*/, double* /*e_rate*/) {}
  /// Structural couplings, appended to `p` as (row, col) with the offsets oq, ov, oe of q, v and e
  /// in the state vector: rows oe + k (r_k depends on q, v, e) and rows ov + i (the generalised force
  /// on v_i depends on e). The e diagonal is added by the caller. Default: dense.
  virtual void jacobianPattern(int nq, int nv, int oq, int ov, int oe, std::vector<std::pair<int, int>>& p) const;
  /// Name of e[k] for failure reports.
  virtual std::string componentName(int k) const { return "e[" + std::to_string(k) + "]"; }
};

/// Linear spring-damper between point_a on body a and point_b on body b (body frames; 0 = world):
/// tension T = k (L - l0) + c dL/dt along the line (N), pulling the points together when T > 0.
class PointToPointSpring : public AppliedForces {
 public:
  PointToPointSpring(int body_a, const Vec3& point_a, int body_b, const Vec3& point_b, double stiffness,
                     double rest_length, double damping = 0.0);
  void apply(double t, const Model& model, const Data& data, const ConstVecRef& q, const ConstVecRef& v, VecRef tau,
             Force* f_ext) const override;
  /// Current length (m); needs forwardKinematics(q).
  double length(const Data& data) const;

 private:
  int a_, b_;
  Vec3 pa_, pb_;
  double k_, l0_, c_;
};

/// Constant generalised force on one velocity coordinate (N m or N), e.g. a drive torque.
class ConstantJointForce : public AppliedForces {
 public:
  ConstantJointForce(int v_index, double value) : i_(v_index), value_(value) {}
  void apply(double, const Model&, const Data&, const ConstVecRef&, const ConstVecRef&, VecRef tau,
             Force*) const override {
    tau[i_] += value_;
  }

 private:
  int i_;
  double value_;
};

class ConstrainedMultibody {
 public:
  ConstrainedMultibody(Model model, std::vector<LoopClosure> closures,
                       std::vector<std::shared_ptr<const AppliedForces>> forces);

  const Model& model() const { return model_; }
  const ConstraintSet& constraints() const { return set_; }
  Data& data() { return data_; }
  int nc() const { return set_.nc(); }

  /// Assembles (see heavesim::assemble): sets the active constraint rows and resizes the
  /// workspaces. Must be called before anything below.
  AssemblyResult assemble(const Eigen::VectorXd& q_guess, const Eigen::VectorXd& v_guess,
                          const AssemblyOptions& options = {});

  /// Mass matrix M (into data().M) and f = tau + J^T f_ext - C(q, v) (into f_), no allocation.
  void dynamicsTerms(double t, const ConstVecRef& q, const ConstVecRef& v);
  /// Constrained accelerations and multipliers with Baumgarte rates alpha, beta (1/s). Solved by
  /// coordinate partitioning (the same solution as the KKT system [M G^T; G 0]): with G = [G_d G_i]
  /// split into nc dependent and nv - nc independent columns (chosen at assembly by a
  /// column-pivoted QR of G), qdd = p + N z with G_d p_d = gamma, N = [-G_d^-1 G_i; 1] the
  /// null space of G, (N^T M N) z = N^T (f - M p), and G_d^T lambda = (f - M qdd)_d. Falls back to
  /// the KKT LU when G_d is near singular at the current configuration (pivot ratio below 1e-9)
  /// or before assembly. Throws std::runtime_error if the KKT solution is not finite (singular G).
  void accelerations(double t, const ConstVecRef& q, const ConstVecRef& v, double alpha, double beta, VecRef qdd,
                     VecRef lambda);
  /// Whether the last accelerations() was solved by partitioning (false: by the KKT LU).
  bool lastSolvePartitioned() const { return partitioned_last_; }
  /// The dependent velocity columns of G chosen at assembly (empty before, or if G's rows are
  /// dependent there; see accelerations).
  const std::vector<int>& dependentColumns() const { return dep_; }
  /// max |g(q)| over the active rows (m or rad).
  double positionResidual(const ConstVecRef& q);
  /// max |G(q) v| over the active rows (m/s or rad/s).
  double velocityResidual(const ConstVecRef& q, const ConstVecRef& v);
  /// Moves q onto g = 0 (minimum-norm Gauss-Newton steps) and v onto G v = 0. Preallocated.
  void project(VecRef q, VecRef v, double tolerance = 1e-14, int max_iterations = 10);

  /// The mass matrix of the last dynamicsTerms / accelerations: data().M (a crba on data() replaces it).
  const Eigen::MatrixXd& massMatrix() const { return data_.M; }
  const Eigen::VectorXd& forces() const { return f_; }
  /// Active-row constraint quantities of the last evaluation.
  const Eigen::VectorXd& g() const { return g_; }
  const Eigen::MatrixXd& G() const { return G_; }
  const Eigen::VectorXd& gdotv() const { return bias_; }

  /// Evaluates g and G (and Gdot v if `bias`, which needs forwardKinematics(q, v, 0) first)
  /// on the active rows from the kinematics in data().
  void evaluate(bool jacobian, bool bias);

  std::string coordinateName(int k) const;  ///< "q[k] (body 'name', revolute)"
  std::string rowName(int k) const;         ///< active row k

 private:
  void resize();
  /// Applied forces (force elements, passive joints), bias forces and M (biasForcesAndMass, fixed
  /// joints merged) into f_ and data_.M, with forwardKinematics(q, v) already in data_
  /// (dynamicsTerms without it).
  void forcesAndMass(double t, const ConstVecRef& q, const ConstVecRef& v);
  /// Chooses the dependent columns dep_ (independent ind_) from G_ (active rows): column-pivoted QR.
  void choosePartition();
  /// The partitioned solve (see accelerations); false if G_d is near singular (nothing written).
  bool partitionedSolve(const ConstVecRef& v, double alpha, double beta, VecRef qdd, VecRef lambda);

  Model model_;
  FixedJointMerge merge_;  ///< the tree with its fixed joints merged (bias forces and mass matrix)
  ConstraintSet set_;
  std::vector<std::shared_ptr<const AppliedForces>> forces_;
  Data data_;
  ConstraintData cd_;
  std::vector<Force> f_ext_;
  Eigen::VectorXd tau_, f_, zero_v_, g_, bias_, rhs_, sol_, dv_, qtmp_, nc_tmp_, nc_tmp2_;
  Eigen::MatrixXd G_, K_, GGt_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_proj_;
  // coordinate partitioning (accelerations)
  std::vector<int> dep_, ind_;  ///< dependent (nc) and independent (nv - nc) velocity columns
  bool partitioned_ = false;
  bool partitioned_last_ = false;  ///< the last accelerations() was solved by partitioning
  /// G_d (then its LU factors), G_d^-1 G_i, M N, N^T M N (then its Cholesky factor)
  Eigen::MatrixXd Gd_, X_, MN_, Mr_;
  std::vector<int> piv_;               ///< row swaps of the LU of G_d
  Eigen::VectorXd y_, r_, z_;
};

/// x = (q, v); see the file comment.
class ConstrainedOde : public OdeSystem {
 public:
  /// `sys` must be assembled and outlive this object.
  explicit ConstrainedOde(ConstrainedMultibody& sys, double baumgarte_alpha = 0.0, double baumgarte_beta = 0.0);
  int size() const override { return nq_ + nv_; }
  void rhs(double t, const double* x, double* xdot) override;
  std::string componentName(int k) const override;
  Eigen::VectorXd state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
  ConstrainedMultibody& system() { return sys_; }

 private:
  ConstrainedMultibody& sys_;
  double alpha_, beta_;
  int nq_, nv_;
  Eigen::VectorXd qdd_, lambda_, qdot_;
};

/// Integrates a ConstrainedOde with integrate() and, if `project`, coordinate projection at every
/// output time: q onto g = 0 and v onto G v = 0 (ConstrainedMultibody::project), after which the
/// integrator restarts from the projected state (for CVODE: order 1 and a new initial step per
/// output interval). `observe` receives the projected states. Statistics are summed over the
/// intervals; `max_drift` (if non-null) receives the largest max |g| (m or rad) seen before
/// projection at the output times. Throws like integrate().
IntegratorStats integrateConstrained(ConstrainedOde& ode, const Eigen::VectorXd& x0, const std::vector<double>& times,
                                     const IntegratorOptions& options, bool project, const Observer& observe,
                                     double* max_drift = nullptr);

/// y = (q, v, e, lambda, mu); see the file comment.
class ConstrainedDae : public DaeSystem {
 public:
  /// `sys` must be assembled; `extras` (optional, may be null: no e) and `sys` must outlive this.
  explicit ConstrainedDae(ConstrainedMultibody& sys, ExtraStates* extras = nullptr);
  int size() const override { return nq_ + nv_ + ne_ + 2 * nc_; }
  int extraOffset() const { return nq_ + nv_; }              ///< index of e[0] in y
  int multiplierOffset() const { return nq_ + nv_ + ne_; }   ///< index of lambda[0] in y
  void residual(double t, const double* y, const double* yp, double* res) override;
  void differentialIds(double* id) const override;
  std::vector<std::pair<int, int>> jacobianPattern() const override;
  std::string componentName(int k) const override;

  /// Consistent (y, y') from consistent (q, v) (and e, size ne; empty without extras): e' from
  /// the extras, lambda and v' from the constrained acceleration system, mu = 0.
  void initialValues(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd& y,
                     Eigen::VectorXd& yp);
  void initialValues(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& e,
                     Eigen::VectorXd& y, Eigen::VectorXd& yp);
  /// Absolute tolerances: `atol` on q, v and e, `multiplier_atol` on lambda and mu (see
  /// DaeOptions::atol_per_component).
  std::vector<double> absoluteTolerances(double atol, double multiplier_atol) const;
  ConstrainedMultibody& system() { return sys_; }

 private:
  ConstrainedMultibody& sys_;
  ExtraStates* extras_;
  int nq_, nv_, ne_, nc_;
  Eigen::VectorXd w_, qdot_, e_rate_;
};

}  // namespace heavesim
