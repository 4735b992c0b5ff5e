#include "solver/constraints.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/LU>
#include <Eigen/QR>

namespace heavesim {

const char* closureTypeName(ClosureType t) {
  switch (t) {
    case ClosureType::Revolute: return "revolute";
    case ClosureType::Prismatic: return "prismatic";
    case ClosureType::Spherical: return "spherical";
    case ClosureType::Fixed: return "fixed";
    case ClosureType::InPlane: return "in-plane";
  }
  return "?";
}

namespace {

std::vector<int> localRows(ClosureType t) {
  switch (t) {
    case ClosureType::Revolute: return {0, 1, 2, 3, 4};
    case ClosureType::Prismatic: return {0, 1, 3, 4, 5};
    case ClosureType::Spherical: return {0, 1, 2};
    case ClosureType::Fixed: return {0, 1, 2, 3, 4, 5};
    case ClosureType::InPlane: return {2};
  }
  return {};
}

/// Translation rows along the axes of J_a (else along the world axes).
bool jointAxisRow(ClosureType t) { return t == ClosureType::Prismatic || t == ClosureType::InPlane; }

std::string rowLabel(ClosureType t, int local) {
  static const char* axis[] = {"x", "y", "z"};
  if (local < 3)
    return jointAxisRow(t) ? std::string("translation along joint ") + axis[local]
                                       : std::string("translation along world ") + axis[local];
  return std::string("rotation about joint ") + axis[local - 3];
}

// Rotation rows: g = s u_a . w_b with u fixed in J_a, w fixed in J_b (columns of R_a, R_b).
struct RotRow {
  int u, w;
  double s;
};
RotRow rotationRow(ClosureType t, int local) {
  if (t == ClosureType::Revolute) return local == 3 ? RotRow{1, 2, -1.0} : RotRow{0, 2, 1.0};
  switch (local) {
    case 3: return {2, 1, 1.0};
    case 4: return {0, 2, 1.0};
    default: return {1, 0, 1.0};
  }
}

}  // namespace

ConstraintSet::ConstraintSet(const Model& model, std::vector<LoopClosure> closures) : closures_(std::move(closures)) {
  const int nb = model.nbodies();
  for (size_t k = 0; k < closures_.size(); ++k) {
    const LoopClosure& c = closures_[k];
    const std::string who = "loop closure " + std::to_string(k) + " '" + c.name + "'";
    if (c.name.empty()) throw std::invalid_argument(who + ": needs a name");
    for (size_t j = 0; j < k; ++j)
      if (closures_[j].name == c.name) throw std::invalid_argument(who + ": duplicate name");
    if (c.body_a < 0 || c.body_a >= nb || c.body_b < 0 || c.body_b >= nb)
      throw std::invalid_argument(who + ": body index " + std::to_string(c.body_a < 0 || c.body_a >= nb ? c.body_a : c.body_b) +
                                  " outside 0.." + std::to_string(nb - 1));
    if (c.body_a == c.body_b) throw std::invalid_argument(who + ": connects body " + std::to_string(c.body_a) + " to itself");
    for (const SE3* X : {&c.X_a_joint, &c.X_b_joint})
      if (!((X->R.transpose() * X->R - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-9) || X->R.determinant() < 0.0)
        throw std::invalid_argument(who + ": joint frame orientation is not a rotation matrix");
    for (int local : localRows(c.type)) rows_.push_back({static_cast<int>(k), local, rowLabel(c.type, local)});
  }
  active_.resize(rows_.size());
  for (size_t r = 0; r < rows_.size(); ++r) active_[r] = static_cast<int>(r);
}

void ConstraintSet::setActive(std::vector<int> rows) {
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  for (int r : rows)
    if (r < 0 || r >= nrows()) throw std::invalid_argument("ConstraintSet::setActive: row " + std::to_string(r) + " does not exist");
  active_ = std::move(rows);
}

std::string ConstraintSet::describe(int row) const {
  const ConstraintRow& r = rows_.at(static_cast<size_t>(row));
  const LoopClosure& c = closures_[static_cast<size_t>(r.closure)];
  return "closure '" + c.name + "' (" + closureTypeName(c.type) + "): " + r.label;
}

ConstraintData::ConstraintData(const Model& model, const ConstraintSet& set)
    : g_all(Eigen::VectorXd::Zero(set.nrows())),
      G_all(Eigen::MatrixXd::Zero(set.nrows(), model.nv)),
      bias_all(Eigen::VectorXd::Zero(set.nrows())),
      J_a(6, model.nv),
      J_b(6, model.nv) {
  all_rows.resize(static_cast<size_t>(set.nrows()));
  for (int r = 0; r < set.nrows(); ++r) all_rows[static_cast<size_t>(r)] = r;
}

void pointJacobian(const Model& model, const Data& data, int i, const Vec3& p, Eigen::Matrix<double, 6, Eigen::Dynamic>& J) {
  J.setZero();
  for (int j = i; j > 0; j = model.parent[j]) {
    const SE3& X = data.X_world_body[j];
    const int nvj = model.joint[j].nv();
    for (int k = 0; k < nvj; ++k) {
      Motion s_body;
      switch (model.joint[j].type) {
        case JointType::Revolute:
        case JointType::Prismatic: s_body = model.S[j]; break;
        case JointType::Spherical: s_body = motion(Vec3::Unit(k), Vec3::Zero()); break;
        default: s_body = Motion::Unit(k); break;  // free: v = [omega; v_origin] in the body frame
      }
      const Motion s = X.actMotion(s_body);  // world coordinates, reference point world origin
      const Vec3 w = s.head<3>();
      J.block<3, 1>(0, model.idx_v[j] + k) = w;
      J.block<3, 1>(3, model.idx_v[j] + k) = s.tail<3>() + w.cross(p);
    }
  }
}

namespace {

/// Evaluates the rows list[0..n) (indices into set.rows(), ascending) into g[k], G.row(k) and
/// b[k] (k = 0..n-1): the closure's kinematics once per closure with a listed row.
template <class GOut>
void evaluateRows(const Model& model, const Data& data, const ConstraintSet& set, ConstraintData& cd, bool jacobian,
                  bool bias, const int* list, int n, double* g_out, GOut& G_out, double* b_out) {
  const auto& closures = set.closures();
  const auto& rows = set.rows();
  int idx = 0;
  while (idx < n) {
    const int k = rows[static_cast<size_t>(list[idx])].closure;
    const LoopClosure& c = closures[static_cast<size_t>(k)];
    const SE3& Xa = data.X_world_body[c.body_a];
    const SE3& Xb = data.X_world_body[c.body_b];
    const Mat3 Ra = Xa.R * c.X_a_joint.R, Rb = Xb.R * c.X_b_joint.R;
    const Vec3 pa = Xa.actPoint(c.X_a_joint.p), pb = Xb.actPoint(c.X_b_joint.p);
    const Vec3 d = pb - pa;
    if (jacobian) {
      pointJacobian(model, data, c.body_a, pa, cd.J_a);
      pointJacobian(model, data, c.body_b, pb, cd.J_b);
    }
    Vec3 wa = Vec3::Zero(), wb = Vec3::Zero(), va = Vec3::Zero(), vb = Vec3::Zero();
    Vec3 aa = Vec3::Zero(), ab = Vec3::Zero(), alpha_a = Vec3::Zero(), alpha_b = Vec3::Zero();
    if (bias) {
      wa = Xa.R * data.v[c.body_a].head<3>();
      wb = Xb.R * data.v[c.body_b].head<3>();
      va = pointVelocity(data, c.body_a, c.X_a_joint.p);
      vb = pointVelocity(data, c.body_b, c.X_b_joint.p);
      aa = pointAcceleration(data, c.body_a, c.X_a_joint.p);
      ab = pointAcceleration(data, c.body_b, c.X_b_joint.p);
      alpha_a = Xa.R * data.a[c.body_a].head<3>();
      alpha_b = Xb.R * data.a[c.body_b].head<3>();
    }
    for (; idx < n && rows[static_cast<size_t>(list[idx])].closure == k; ++idx) {
      const int local = rows[static_cast<size_t>(list[idx])].local;
      const int r = idx;
      if (local < 3 && !jointAxisRow(c.type)) {
        g_out[r] = d[local];
        if (jacobian) G_out.row(r) = cd.J_b.row(3 + local) - cd.J_a.row(3 + local);
        if (bias) b_out[r] = ab[local] - aa[local];
      } else if (local < 3) {
        const Vec3 u = Ra.col(local);
        const Vec3 uxd = u.cross(d);
        g_out[r] = u.dot(d);
        if (jacobian)
          G_out.row(r) = u.transpose() * (cd.J_b.bottomRows<3>() - cd.J_a.bottomRows<3>()) +
                         uxd.transpose() * cd.J_a.topRows<3>();
        if (bias) {
          const Vec3 dv = vb - va, udot = wa.cross(u);
          b_out[r] = alpha_a.dot(uxd) + wa.dot(udot.cross(d) + u.cross(dv)) + udot.dot(dv) + u.dot(ab - aa);
        }
      } else {
        const RotRow rr = rotationRow(c.type, local);
        const Vec3 u = Ra.col(rr.u), w = Rb.col(rr.w);
        const Vec3 cvec = rr.s * w.cross(u);
        g_out[r] = rr.s * u.dot(w);
        if (jacobian) G_out.row(r) = cvec.transpose() * (cd.J_b.topRows<3>() - cd.J_a.topRows<3>());
        if (bias)
          b_out[r] = cvec.dot(alpha_b - alpha_a) + rr.s * (wb - wa).dot(wb.cross(w).cross(u) + w.cross(wa.cross(u)));
      }
    }
  }
}

}  // namespace

void evaluateConstraints(const Model& model, const Data& data, const ConstraintSet& set, ConstraintData& cd,
                         bool jacobian, bool bias) {
  evaluateRows(model, data, set, cd, jacobian, bias, cd.all_rows.data(), set.nrows(), cd.g_all.data(), cd.G_all,
               cd.bias_all.data());
}

void evaluateActiveConstraints(const Model& model, const Data& data, const ConstraintSet& set, ConstraintData& cd,
                               bool jacobian, bool bias, VecRef g, Eigen::Ref<Eigen::MatrixXd> G, VecRef b) {
  evaluateRows(model, data, set, cd, jacobian, bias, set.active().data(), set.nc(), g.data(), G, b.data());
}

void gatherActive(const ConstraintSet& set, const Eigen::VectorXd& all, VecRef out) {
  const auto& act = set.active();
  for (size_t k = 0; k < act.size(); ++k) out[static_cast<Eigen::Index>(k)] = all[act[k]];
}

void gatherActive(const ConstraintSet& set, const Eigen::MatrixXd& all, Eigen::Ref<Eigen::MatrixXd> out) {
  const auto& act = set.active();
  for (size_t k = 0; k < act.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = all.row(act[k]);
}

RedundancyReport selectIndependentRows(const Model& model, const Data& data, ConstraintSet& set, ConstraintData& cd,
                                       double rank_tolerance) {
  evaluateConstraints(model, data, set, cd, true, false);
  RedundancyReport rep;
  if (set.nrows() == 0) return rep;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(cd.G_all.transpose());
  qr.setThreshold(rank_tolerance);
  rep.rank = static_cast<int>(qr.rank());
  const auto& perm = qr.colsPermutation().indices();
  std::vector<int> keep;
  for (int k = 0; k < set.nrows(); ++k) {
    if (k < rep.rank)
      keep.push_back(perm[k]);
    else
      rep.dropped.push_back(perm[k]);
  }
  std::sort(rep.dropped.begin(), rep.dropped.end());
  for (int r : rep.dropped) rep.messages.push_back("redundant constraint row dropped: " + set.describe(r));
  set.setActive(std::move(keep));
  return rep;
}

namespace {

std::vector<int> freeColumns(int nv, const std::vector<int>& held) {
  std::vector<char> is_held(static_cast<size_t>(nv), 0);
  for (int h : held) {
    if (h < 0 || h >= nv)
      throw std::invalid_argument("assemble: held coordinate " + std::to_string(h) + " is not a velocity index 0.." +
                                  std::to_string(nv - 1));
    is_held[static_cast<size_t>(h)] = 1;
  }
  std::vector<int> f;
  for (int k = 0; k < nv; ++k)
    if (!is_held[static_cast<size_t>(k)]) f.push_back(k);
  return f;
}

int worstRow(const Eigen::VectorXd& g) {
  Eigen::Index i = 0;
  if (g.size()) g.cwiseAbs().maxCoeff(&i);
  return static_cast<int>(i);
}

}  // namespace

AssemblyResult assemble(const Model& model, Data& data, ConstraintSet& set, ConstraintData& cd,
                        const Eigen::VectorXd& q_guess, const Eigen::VectorXd& v_guess, const AssemblyOptions& opt) {
  if (q_guess.size() != model.nq || v_guess.size() != model.nv)
    throw std::invalid_argument("assemble: q has " + std::to_string(q_guess.size()) + " entries (model nq = " +
                                std::to_string(model.nq) + "), v has " + std::to_string(v_guess.size()) +
                                " (model nv = " + std::to_string(model.nv) + ")");
  const std::vector<int> cols = freeColumns(model.nv, opt.held);
  const int nf = static_cast<int>(cols.size());
  AssemblyResult res;
  res.q = q_guess;
  res.v = v_guess;
  // all rows take part in Gauss-Newton (minimum-norm steps cope with redundant rows)
  std::vector<int> all(static_cast<size_t>(set.nrows()));
  for (int r = 0; r < set.nrows(); ++r) all[static_cast<size_t>(r)] = r;
  set.setActive(all);
  Eigen::MatrixXd Gf(set.nrows(), nf);
  Eigen::VectorXd dv = Eigen::VectorXd::Zero(model.nv), qn(model.nq);
  forwardKinematics(model, data, res.q);
  evaluateConstraints(model, data, set, cd, true, false);
  double err = set.nrows() ? cd.g_all.cwiseAbs().maxCoeff() : 0.0;
  int it = 0;
  for (; it < opt.max_iterations && err > opt.tolerance; ++it) {
    for (int k = 0; k < nf; ++k) Gf.col(k) = cd.G_all.col(cols[static_cast<size_t>(k)]);
    const Eigen::VectorXd step = Gf.completeOrthogonalDecomposition().solve(-cd.g_all);
    dv.setZero();
    for (int k = 0; k < nf; ++k) dv[cols[static_cast<size_t>(k)]] = step[k];
    // damped: halve the step until the residual decreases
    double lambda = 1.0, err_new = err;
    for (int ls = 0; ls < 30; ++ls, lambda *= 0.5) {
      integrateConfiguration(model, res.q, dv, lambda, qn);
      forwardKinematics(model, data, qn);
      evaluateConstraints(model, data, set, cd, true, false);
      err_new = cd.g_all.cwiseAbs().maxCoeff();
      if (err_new < err) break;
    }
    if (!(err_new < err)) break;  // no descent: a least-squares minimum with g != 0
    res.q = qn;
    err = err_new;
  }
  res.iterations = it;
  res.residual = err;
  if (!(err <= opt.tolerance)) {
    const int w = worstRow(cd.g_all);
    throw std::runtime_error("cannot assemble the mechanism: after " + std::to_string(it) +
                             " Gauss-Newton iterations the largest closure residual is " + std::to_string(err) +
                             " (m or rad) at " + set.describe(w) +
                             (opt.held.empty() ? "" : "; the held coordinates may over-determine it"));
  }
  normalizeConfiguration(model, res.q);
  forwardKinematics(model, data, res.q);
  res.redundancy = selectIndependentRows(model, data, set, cd, opt.rank_tolerance);
  // velocity projection onto G v = 0 (active rows), held velocities unchanged
  const int nc = set.nc();
  Eigen::MatrixXd G(nc, model.nv), Gfa(nc, nf);
  gatherActive(set, cd.G_all, G);
  for (int k = 0; k < nf; ++k) Gfa.col(k) = G.col(cols[static_cast<size_t>(k)]);
  const Eigen::VectorXd Gv = G * res.v;
  const Eigen::VectorXd step = Gfa.completeOrthogonalDecomposition().solve(-Gv);
  for (int k = 0; k < nf; ++k) res.v[cols[static_cast<size_t>(k)]] += step[k];
  const Eigen::VectorXd Gv_new = G * res.v;
  const double vscale = std::max(1.0, v_guess.cwiseAbs().maxCoeff());
  if (nc && Gv_new.cwiseAbs().maxCoeff() > 1e3 * opt.tolerance * vscale)
    throw std::runtime_error("cannot make the velocities consistent with the held coordinates: |G v| = " +
                             std::to_string(Gv_new.cwiseAbs().maxCoeff()) + " at " +
                             set.describe(set.active()[static_cast<size_t>(worstRow(Gv_new))]));
  return res;
}

}  // namespace heavesim
