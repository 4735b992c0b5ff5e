#include "solver/constrained_system.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include <Eigen/QR>

namespace heavesim {

PointToPointSpring::PointToPointSpring(int body_a, const Vec3& point_a, int body_b, const Vec3& point_b,
                                       double stiffness, double rest_length, double damping)
    : a_(body_a), b_(body_b), pa_(point_a), pb_(point_b), k_(stiffness), l0_(rest_length), c_(damping) {
  if (body_a == body_b) throw std::invalid_argument("PointToPointSpring: both ends on body " + std::to_string(body_a));
  if (!(stiffness >= 0.0) || !(rest_length >= 0.0) || !(damping >= 0.0))
    throw std::invalid_argument("PointToPointSpring: stiffness (N/m), rest length (m) and damping (N s/m) must be >= 0");
}

double PointToPointSpring::length(const Data& data) const {
  return (pointPosition(data, b_, pb_) - pointPosition(data, a_, pa_)).norm();
}

void PointToPointSpring::apply(double, const Model&, const Data& data, const ConstVecRef&, const ConstVecRef&, VecRef,
                               Force* f_ext) const {
  const Vec3 d = pointPosition(data, b_, pb_) - pointPosition(data, a_, pa_);
  const double L = d.norm();
  if (!(L > 1e-12)) throw std::runtime_error("point-to-point spring: the end points coincide (length 0 m)");
  const Vec3 u = d / L;
  const double Ldot = u.dot(pointVelocity(data, b_, pb_) - pointVelocity(data, a_, pa_));
  const double T = k_ * (L - l0_) + c_ * Ldot;
  if (a_ > 0) f_ext[a_] += pointForceToBody(data, a_, pa_, T * u);
  if (b_ > 0) f_ext[b_] += pointForceToBody(data, b_, pb_, -T * u);
}

ConstrainedMultibody::ConstrainedMultibody(Model model, std::vector<LoopClosure> closures,
                                           std::vector<std::shared_ptr<const AppliedForces>> forces)
    : model_(std::move(model)),
      merge_(model_),
      set_(model_, std::move(closures)),
      forces_(std::move(forces)),
      data_(model_),
      cd_(model_, set_),
      f_ext_(static_cast<size_t>(model_.nbodies()), Force::Zero()),
      tau_(model_.nv),
      f_(model_.nv),
      zero_v_(Eigen::VectorXd::Zero(model_.nv)),
      dv_(model_.nv),
      qtmp_(model_.nq) {
  for (const auto& f : forces_)
    if (!f) throw std::invalid_argument("ConstrainedMultibody: null force element");
  resize();
}

void ConstrainedMultibody::resize() {
  const int nv = model_.nv, nc = set_.nc();
  g_.setZero(nc);
  bias_.setZero(nc);
  nc_tmp_.setZero(nc);
  nc_tmp2_.setZero(nc);
  G_.setZero(nc, nv);
  K_.setZero(nv + nc, nv + nc);
  rhs_.setZero(nv + nc);
  sol_.setZero(nv + nc);
  GGt_.setZero(nc, nc);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(nv + nc);
  lu_proj_ = Eigen::PartialPivLU<Eigen::MatrixXd>(nc);
  partitioned_ = false;
  const int ni = nv - nc;
  if (ni < 0) return;
  Gd_.setZero(nc, nc);
  piv_.assign(static_cast<size_t>(nc), 0);
  X_.setZero(nc, ni);
  MN_.setZero(nv, ni);
  Mr_.setZero(ni, ni);
  y_.setZero(nc);
  r_.setZero(nv);
  z_.setZero(ni);
}

void ConstrainedMultibody::choosePartition() {
  const int nv = model_.nv, nc = set_.nc();
  partitioned_ = false;
  dep_.clear();
  ind_.clear();
  if (nc > nv) return;
  std::vector<char> is_dep(static_cast<size_t>(nv), 0);
  if (nc > 0) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(G_);
    if (qr.rank() < nc) return;  // dependent rows left active: the KKT LU reports it
    const auto& perm = qr.colsPermutation().indices();
    for (int k = 0; k < nc; ++k) is_dep[static_cast<size_t>(perm[k])] = 1;
  }
  for (int k = 0; k < nv; ++k) (is_dep[static_cast<size_t>(k)] ? dep_ : ind_).push_back(k);
  partitioned_ = true;
}

AssemblyResult ConstrainedMultibody::assemble(const Eigen::VectorXd& q_guess, const Eigen::VectorXd& v_guess,
                                              const AssemblyOptions& options) {
  AssemblyResult r = heavesim::assemble(model_, data_, set_, cd_, q_guess, v_guess, options);
  resize();
  forwardKinematics(model_, data_, r.q);
  evaluate(true, false);
  choosePartition();
  return r;
}

void ConstrainedMultibody::dynamicsTerms(double t, const ConstVecRef& q, const ConstVecRef& v) {
  forwardKinematics(model_, data_, q, v);
  forcesAndMass(t, q, v);
}

void ConstrainedMultibody::forcesAndMass(double t, const ConstVecRef& q, const ConstVecRef& v) {
  tau_.setZero();
  for (auto& f : f_ext_) f.setZero();
  passiveJointForces(model_, q, v, tau_);
  for (const auto& fe : forces_) fe->apply(t, model_, data_, q, v, tau_, f_ext_.data());
  biasForcesAndMass(model_, merge_, data_, f_ext_.data());  // from the kinematics in data_
  f_ = tau_ - data_.nle;
}

void ConstrainedMultibody::evaluate(bool jacobian, bool bias) {
  evaluateActiveConstraints(model_, data_, set_, cd_, jacobian, bias, g_, G_, bias_);
}

void ConstrainedMultibody::accelerations(double t, const ConstVecRef& q, const ConstVecRef& v, double alpha,
                                         double beta, VecRef qdd, VecRef lambda) {
  const int nv = model_.nv, nc = set_.nc();
  // one kinematics pass for the constraints (poses, velocities, velocity-product accelerations),
  // the force elements, the bias forces and the mass matrix
  forwardKinematics(model_, data_, q, v, zero_v_);
  evaluate(true, true);
  forcesAndMass(t, q, v);
  partitioned_last_ = partitioned_ && partitionedSolve(v, alpha, beta, qdd, lambda);
  if (partitioned_last_) return;
  K_.topLeftCorner(nv, nv) = data_.M;
  K_.topRightCorner(nv, nc) = G_.transpose();
  K_.bottomLeftCorner(nc, nv) = G_;
  rhs_.head(nv) = f_;
  rhs_.tail(nc).noalias() = (-2.0 * alpha) * G_ * v;
  rhs_.tail(nc) -= bias_ + (beta * beta) * g_;
  lu_.compute(K_);
  sol_ = lu_.solve(rhs_);
  if (!sol_.allFinite())
    throw std::runtime_error("constrained accelerations are not finite (singular constraint Jacobian or mass matrix?)");
  qdd = sol_.head(nv);
  lambda = sol_.tail(nc);
}

namespace {

// Small dense factorisations on column-major n x n storage (leading dimension n), written out
// because Eigen's dynamic-size LU and triangular solves cost more in dispatch than in arithmetic
// at the sizes of a mechanism's constraint set (about 8 x 8). No allocation.

/// In place P A = L U with partial pivoting (L unit lower, U upper); piv[k]: the row swapped
/// with row k at step k. False if a pivot column is zero.
bool luFactor(double* A, int n, int* piv) {
  for (int k = 0; k < n; ++k) {
    double* ck = A + static_cast<ptrdiff_t>(n) * k;
    int p = k;
    double amax = std::abs(ck[k]);
    for (int i = k + 1; i < n; ++i)
      if (std::abs(ck[i]) > amax) amax = std::abs(ck[i]), p = i;
    piv[k] = p;
    if (!(amax > 0.0)) return false;
    if (p != k)
      for (int j = 0; j < n; ++j) std::swap(A[k + static_cast<ptrdiff_t>(n) * j], A[p + static_cast<ptrdiff_t>(n) * j]);
    const double d = ck[k];
    for (int i = k + 1; i < n; ++i) ck[i] /= d;
    for (int j = k + 1; j < n; ++j) {
      double* cj = A + static_cast<ptrdiff_t>(n) * j;
      const double u = cj[k];
      for (int i = k + 1; i < n; ++i) cj[i] -= ck[i] * u;
    }
  }
  return true;
}

/// x := A^-1 x with the factors of luFactor.
void luSolve(const double* A, int n, const int* piv, double* x) {
  for (int k = 0; k < n; ++k)
    if (piv[k] != k) std::swap(x[k], x[piv[k]]);
  for (int k = 0; k < n; ++k) {
    const double* c = A + static_cast<ptrdiff_t>(n) * k;
    const double xk = x[k];
    for (int i = k + 1; i < n; ++i) x[i] -= c[i] * xk;
  }
  for (int k = n - 1; k >= 0; --k) {
    const double* c = A + static_cast<ptrdiff_t>(n) * k;
    x[k] /= c[k];
    const double xk = x[k];
    for (int i = 0; i < k; ++i) x[i] -= c[i] * xk;
  }
}

/// x := A^-T x with the factors of luFactor (A^T = U^T L^T P).
void luSolveTransposed(const double* A, int n, const int* piv, double* x) {
  for (int k = 0; k < n; ++k) {  // U^T y = x
    const double* c = A + static_cast<ptrdiff_t>(n) * k;
    double s = x[k];
    for (int i = 0; i < k; ++i) s -= c[i] * x[i];
    x[k] = s / c[k];
  }
  for (int k = n - 1; k >= 0; --k) {  // L^T z = y
    const double* c = A + static_cast<ptrdiff_t>(n) * k;
    double s = x[k];
    for (int i = k + 1; i < n; ++i) s -= c[i] * x[i];
    x[k] = s;
  }
  for (int k = n - 1; k >= 0; --k)
    if (piv[k] != k) std::swap(x[k], x[piv[k]]);
}

/// In place A = L L^T (lower triangle) of a symmetric A; false unless positive definite.
bool choleskyFactor(double* A, int n) {
  for (int k = 0; k < n; ++k) {
    double* ck = A + static_cast<ptrdiff_t>(n) * k;
    double d = ck[k];
    for (int j = 0; j < k; ++j) d -= A[k + static_cast<ptrdiff_t>(n) * j] * A[k + static_cast<ptrdiff_t>(n) * j];
    if (!(d > 0.0)) return false;
    d = std::sqrt(d);
    ck[k] = d;
    for (int i = k + 1; i < n; ++i) {
      double s = ck[i];
      for (int j = 0; j < k; ++j) s -= A[i + static_cast<ptrdiff_t>(n) * j] * A[k + static_cast<ptrdiff_t>(n) * j];
      ck[i] = s / d;
    }
  }
  return true;
}

/// x := A^-1 x with the factor of choleskyFactor.
void choleskySolve(const double* L, int n, double* x) {
  for (int k = 0; k < n; ++k) {
    const double* c = L + static_cast<ptrdiff_t>(n) * k;
    x[k] /= c[k];
    for (int i = k + 1; i < n; ++i) x[i] -= c[i] * x[k];
  }
  for (int k = n - 1; k >= 0; --k) {
    const double* c = L + static_cast<ptrdiff_t>(n) * k;
    double s = x[k];
    for (int i = k + 1; i < n; ++i) s -= c[i] * x[i];
    x[k] = s / c[k];
  }
}

}  // namespace

bool ConstrainedMultibody::partitionedSolve(const ConstVecRef& v, double alpha, double beta, VecRef qdd,
                                            VecRef lambda) {
  const int nv = model_.nv, nc = set_.nc(), ni = static_cast<int>(ind_.size());
  const int* dep = dep_.data();
  const int* ind = ind_.data();
  const double* M = data_.M.data();  // column-major nv x nv, symmetric
  const double* f = f_.data();
  const auto Mcol = [&](int j) { return M + static_cast<ptrdiff_t>(nv) * j; };
  double* X = X_.data();  // nc x ni: G_d^-1 G_i
  double* y = y_.data();  // nc: G_d^-1 gamma
  if (nc > 0) {
    for (int k = 0; k < nc; ++k) Gd_.col(k) = G_.col(dep[k]);
    if (!luFactor(Gd_.data(), nc, piv_.data())) return false;
    double dmin = std::abs(Gd_(0, 0)), dmax = dmin;
    for (int k = 1; k < nc; ++k) dmin = std::min(dmin, std::abs(Gd_(k, k))), dmax = std::max(dmax, std::abs(Gd_(k, k)));
    if (!(dmin > 1e-9 * dmax)) return false;
    // gamma = G qdd: -Gdot v - 2 alpha G v - beta^2 g
    const double* G = G_.data();
    for (int k = 0; k < nc; ++k) y[k] = 0.0;
    for (int j = 0; j < nv; ++j) {
      const double vj = v[j];
      const double* Gj = G + static_cast<ptrdiff_t>(nc) * j;
      for (int k = 0; k < nc; ++k) y[k] += Gj[k] * vj;
    }
    for (int k = 0; k < nc; ++k) y[k] = (-2.0 * alpha) * y[k] - (bias_[k] + (beta * beta) * g_[k]);
    luSolve(Gd_.data(), nc, piv_.data(), y);
    for (int a = 0; a < ni; ++a) {
      double* Xa = X + static_cast<ptrdiff_t>(nc) * a;
      const double* Ga = G + static_cast<ptrdiff_t>(nc) * ind[a];
      for (int k = 0; k < nc; ++k) Xa[k] = Ga[k];
      luSolve(Gd_.data(), nc, piv_.data(), Xa);
    }
  }
  // qdd = p + N z with N = [-X; 1] (rows dep, ind) and p = [y; 0]: the reduced system
  // (N^T M N) z = N^T (f - M p); MN = M N, r = f - M p
  double* MN = MN_.data();
  for (int a = 0; a < ni; ++a) {
    double* MNa = MN + static_cast<ptrdiff_t>(nv) * a;
    const double* Ma = Mcol(ind[a]);
    for (int i = 0; i < nv; ++i) MNa[i] = Ma[i];
    for (int k = 0; k < nc; ++k) {
      const double x = X[k + static_cast<ptrdiff_t>(nc) * a];
      const double* Mk = Mcol(dep[k]);
      for (int i = 0; i < nv; ++i) MNa[i] -= Mk[i] * x;
    }
  }
  double* r = r_.data();
  for (int i = 0; i < nv; ++i) r[i] = f[i];
  for (int k = 0; k < nc; ++k) {
    const double* Mk = Mcol(dep[k]);
    for (int i = 0; i < nv; ++i) r[i] -= Mk[i] * y[k];
  }
  double* Mr = Mr_.data();
  double* z = z_.data();
  for (int b = 0; b < ni; ++b) {
    const double* Xb = X + static_cast<ptrdiff_t>(nc) * b;
    for (int a = 0; a <= b; ++a) {  // the lower triangle (row b >= column a): all choleskyFactor reads
      const double* MNa = MN + static_cast<ptrdiff_t>(nv) * a;
      double s = MNa[ind[b]];
      for (int k = 0; k < nc; ++k) s -= Xb[k] * MNa[dep[k]];
      Mr[b + static_cast<ptrdiff_t>(ni) * a] = s;
    }
    double s = r[ind[b]];
    for (int k = 0; k < nc; ++k) s -= Xb[k] * r[dep[k]];
    z[b] = s;
  }
  if (!choleskyFactor(Mr, ni)) return false;
  choleskySolve(Mr, ni, z);
  for (int b = 0; b < ni; ++b) qdd[ind[b]] = z[b];
  for (int k = 0; k < nc; ++k) {
    double s = y[k];
    for (int b = 0; b < ni; ++b) s -= X[k + static_cast<ptrdiff_t>(nc) * b] * z[b];
    qdd[dep[k]] = s;
  }
  // G^T lambda = f - M qdd, whose dependent rows determine lambda (M symmetric: its columns)
  if (nc > 0) {
    for (int k = 0; k < nc; ++k) {
      const double* Mk = Mcol(dep[k]);
      double s = f[dep[k]];
      for (int i = 0; i < nv; ++i) s -= Mk[i] * qdd[i];
      lambda[k] = s;
    }
    luSolveTransposed(Gd_.data(), nc, piv_.data(), lambda.data());
  }
  if (!qdd.allFinite() || !lambda.allFinite()) return false;
  return true;
}

double ConstrainedMultibody::positionResidual(const ConstVecRef& q) {
  forwardKinematics(model_, data_, q);
  evaluate(false, false);
  return g_.size() ? g_.cwiseAbs().maxCoeff() : 0.0;
}

double ConstrainedMultibody::velocityResidual(const ConstVecRef& q, const ConstVecRef& v) {
  forwardKinematics(model_, data_, q);
  evaluate(true, false);
  if (!g_.size()) return 0.0;
  nc_tmp_.noalias() = G_ * v;
  return nc_tmp_.cwiseAbs().maxCoeff();
}

void ConstrainedMultibody::project(VecRef q, VecRef v, double tolerance, int max_iterations) {
  if (set_.nc() == 0) return;
  for (int it = 0; it < max_iterations; ++it) {
    forwardKinematics(model_, data_, q);
    evaluate(true, false);
    if (g_.cwiseAbs().maxCoeff() <= tolerance) break;
    GGt_.noalias() = G_ * G_.transpose();
    lu_proj_.compute(GGt_);
    nc_tmp_ = lu_proj_.solve(g_);
    dv_.noalias() = -G_.transpose() * nc_tmp_;
    integrateConfiguration(model_, q, dv_, 1.0, qtmp_);
    q = qtmp_;
  }
  forwardKinematics(model_, data_, q);
  evaluate(true, false);
  GGt_.noalias() = G_ * G_.transpose();
  lu_proj_.compute(GGt_);
  nc_tmp2_.noalias() = G_ * v;
  nc_tmp_ = lu_proj_.solve(nc_tmp2_);
  v.noalias() -= G_.transpose() * nc_tmp_;
}

std::string ConstrainedMultibody::coordinateName(int k) const {
  for (int i = 1; i < model_.nbodies(); ++i) {
    const int nq = model_.joint[i].nq();
    if (k >= model_.idx_q[i] && k < model_.idx_q[i] + nq)
      return "q[" + std::to_string(k) + "] (body '" + model_.name[i] + "', " + jointTypeName(model_.joint[i].type) + ")";
  }
  return "q[" + std::to_string(k) + "]";
}

std::string ConstrainedMultibody::rowName(int k) const { return set_.describe(set_.active().at(static_cast<size_t>(k))); }

ConstrainedOde::ConstrainedOde(ConstrainedMultibody& sys, double alpha, double beta)
    : sys_(sys),
      alpha_(alpha),
      beta_(beta),
      nq_(sys.model().nq),
      nv_(sys.model().nv),
      qdd_(sys.model().nv),
      lambda_(sys.nc()),
      qdot_(sys.model().nq) {
  if (!(alpha >= 0.0) || !(beta >= 0.0))
    throw std::invalid_argument("ConstrainedOde: Baumgarte rates alpha, beta (1/s) must be >= 0");
}

void ConstrainedOde::rhs(double t, const double* x, double* xdot) {
  const Eigen::Map<const Eigen::VectorXd> q(x, nq_), v(x + nq_, nv_);
  Eigen::Map<Eigen::VectorXd> qd(xdot, nq_), vd(xdot + nq_, nv_);
  sys_.accelerations(t, q, v, alpha_, beta_, vd, lambda_);
  configurationRate(sys_.model(), q, v, qd);
}

std::string ConstrainedOde::componentName(int k) const {
  if (k < nq_) return sys_.coordinateName(k);
  return "v[" + std::to_string(k - nq_) + "]";
}

Eigen::VectorXd ConstrainedOde::state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  Eigen::VectorXd x(nq_ + nv_);
  x << q, v;
  return x;
}

IntegratorStats integrateConstrained(ConstrainedOde& ode, const Eigen::VectorXd& x0, const std::vector<double>& times,
                                     const IntegratorOptions& options, bool project, const Observer& observe,
                                     double* max_drift) {
  ConstrainedMultibody& sys = ode.system();
  const int nq = sys.model().nq, nv = sys.model().nv;
  double drift = 0.0;
  auto measure = [&](const Eigen::VectorXd& x) { drift = std::max(drift, sys.positionResidual(x.head(nq))); };
  if (!project) {
    const IntegratorStats st = integrate(ode, x0, times, options, [&](double t, const Eigen::VectorXd& x) {
      measure(x);
      observe(t, x);
    });
    if (max_drift) *max_drift = drift;
    return st;
  }
  if (times.empty()) throw std::invalid_argument("integrateConstrained: no output times");
  IntegratorStats total;
  Eigen::VectorXd x = x0;
  auto projectState = [&](Eigen::VectorXd& s) {
    measure(s);
    Eigen::Ref<Eigen::VectorXd> q = s.head(nq), v = s.segment(nq, nv);
    sys.project(q, v);
  };
  projectState(x);
  observe(times.front(), x);
  for (size_t k = 1; k < times.size(); ++k) {
    Eigen::VectorXd x_end = x;
    auto add = [&](const IntegratorStats& st) {
      total.steps += st.steps;
      total.rhs_evaluations += st.rhs_evaluations;
      total.jacobian_evaluations += st.jacobian_evaluations;
      total.linear_solver_setups += st.linear_solver_setups;
      total.error_test_failures += st.error_test_failures;
      total.nonlinear_failures += st.nonlinear_failures;
      total.last_step = st.last_step;
    };
    try {
      add(integrate(ode, x, {times[k - 1], times[k]}, options, [&](double t, const Eigen::VectorXd& xs) {
        if (t == times[k]) x_end = xs;
      }));
    } catch (IntegrationError& e) {
      add(e.stats);
      e.stats = total;
      if (max_drift) *max_drift = drift;
      throw;
    }
    x = x_end;
    projectState(x);
    observe(times[k], x);
  }
  if (max_drift) *max_drift = drift;
  return total;
}

void ExtraStates::jacobianPattern(int nq, int nv, int oq, int ov, int oe, std::vector<std::pair<int, int>>& p) const {
  const int ne = size();
  for (int k = oe; k < oe + ne; ++k) {
    for (int j = oq; j < oq + nq; ++j) p.emplace_back(k, j);
    for (int j = ov; j < ov + nv; ++j) p.emplace_back(k, j);
    for (int j = oe; j < oe + ne; ++j) p.emplace_back(k, j);
  }
  for (int i = ov; i < ov + nv; ++i)
    for (int j = oe; j < oe + ne; ++j) p.emplace_back(i, j);
}

ConstrainedDae::ConstrainedDae(ConstrainedMultibody& sys, ExtraStates* extras)
    : sys_(sys),
      extras_(extras),
      nq_(sys.model().nq),
      nv_(sys.model().nv),
      ne_(extras ? extras->size() : 0),
      nc_(sys.nc()),
      w_(sys.model().nv),
      qdot_(sys.model().nq),
      e_rate_(ne_) {}

void ConstrainedDae::residual(double t, const double* y, const double* yp, double* res) {
  const int oe = nq_ + nv_, ol = oe + ne_, om = ol + nc_;
  const Eigen::Map<const Eigen::VectorXd> q(y, nq_), v(y + nq_, nv_), lambda(y + ol, nc_), mu(y + om, nc_);
  const Eigen::Map<const Eigen::VectorXd> qp(yp, nq_), vp(yp + nq_, nv_);
  Eigen::Map<Eigen::VectorXd> rq(res, nq_), rv(res + nq_, nv_), rl(res + ol, nc_), rm(res + om, nc_);
  if (extras_) extras_->evaluate(t, q, v, y + oe, e_rate_.data());  // inputs of the force elements first
  sys_.dynamicsTerms(t, q, v);  // leaves the body poses of q in data()
  if (extras_) {
    extras_->finish(t, q, v, vp, y + oe, e_rate_.data());
    for (int k = 0; k < ne_; ++k) res[oe + k] = yp[oe + k] - e_rate_[k];
  }
  sys_.evaluate(true, false);
  const Eigen::MatrixXd& G = sys_.G();
  w_ = v;
  w_.noalias() += G.transpose() * mu;
  configurationRate(sys_.model(), q, w_, qdot_);
  rq = qp - qdot_;
  rv.noalias() = sys_.massMatrix() * vp;
  rv -= sys_.forces();
  rv.noalias() += G.transpose() * lambda;
  rl.noalias() = G * v;
  rm = sys_.g();
}

void ConstrainedDae::differentialIds(double* id) const {
  for (int k = 0; k < size(); ++k) id[k] = k < nq_ + nv_ + ne_ ? 1.0 : 0.0;
}

std::vector<std::pair<int, int>> ConstrainedDae::jacobianPattern() const {
  std::vector<std::pair<int, int>> p;
  const int oq = 0, ov = nq_, oe = nq_ + nv_, ol = oe + ne_, om = ol + nc_;
  auto block = [&](int r0, int nr, int c0, int ncol) {
    for (int j = c0; j < c0 + ncol; ++j)
      for (int i = r0; i < r0 + nr; ++i) p.emplace_back(i, j);
  };
  block(oq, nq_, oq, nq_);  // q rows: q (G^T mu, quaternion rates), v, mu
  block(oq, nq_, ov, nv_);
  block(oq, nq_, om, nc_);
  block(ov, nv_, oq, nq_);  // v rows: q, v (forces, M v'), lambda
  block(ov, nv_, ov, nv_);
  block(ov, nv_, ol, nc_);
  block(ol, nc_, oq, nq_);  // G v rows: q, v
  block(ol, nc_, ov, nv_);
  block(om, nc_, oq, nq_);  // g rows: q
  if (extras_) {            // e rows: e' (diagonal) and the extras' couplings; v rows: forces on e
    for (int k = oe; k < oe + ne_; ++k) p.emplace_back(k, k);
    extras_->jacobianPattern(nq_, nv_, oq, ov, oe, p);
  }
  return p;
}

std::string ConstrainedDae::componentName(int k) const {
  if (k < nq_) return sys_.coordinateName(k);
  if (k < nq_ + nv_) return "v[" + std::to_string(k - nq_) + "]";
  if (k < nq_ + nv_ + ne_) return extras_->componentName(k - nq_ - nv_);
  const int l = k - nq_ - nv_ - ne_;
  if (l < nc_) return "lambda[" + std::to_string(l) + "] (" + sys_.rowName(l) + ")";
  return "mu[" + std::to_string(l - nc_) + "] (" + sys_.rowName(l - nc_) + ")";
}

void ConstrainedDae::initialValues(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd& y,
                                   Eigen::VectorXd& yp) {
  initialValues(t, q, v, Eigen::VectorXd(), y, yp);
}

void ConstrainedDae::initialValues(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                   const Eigen::VectorXd& e, Eigen::VectorXd& y, Eigen::VectorXd& yp) {
  if (q.size() != nq_ || v.size() != nv_) throw std::invalid_argument("ConstrainedDae::initialValues: wrong q or v size");
  if (e.size() != ne_)
    throw std::invalid_argument("ConstrainedDae::initialValues: " + std::to_string(e.size()) +
                                " extra states, the system has " + std::to_string(ne_));
  Eigen::VectorXd qdd(nv_), lambda(nc_), qdot(nq_), e_rate(ne_);
  if (extras_) extras_->evaluate(t, q, v, e.data(), e_rate.data());
  sys_.accelerations(t, q, v, 0.0, 0.0, qdd, lambda);
  if (extras_) extras_->finish(t, q, v, qdd, e.data(), e_rate.data());
  configurationRate(sys_.model(), q, v, qdot);
  y.setZero(size());
  yp.setZero(size());
  y << q, v, e, lambda, Eigen::VectorXd::Zero(nc_);
  yp << qdot, qdd, e_rate, Eigen::VectorXd::Zero(2 * nc_);
}

std::vector<double> ConstrainedDae::absoluteTolerances(double atol, double multiplier_atol) const {
  std::vector<double> a(static_cast<size_t>(size()), atol);
  for (int k = nq_ + nv_ + ne_; k < size(); ++k) a[static_cast<size_t>(k)] = multiplier_atol;
  return a;
}

}  // namespace heavesim
