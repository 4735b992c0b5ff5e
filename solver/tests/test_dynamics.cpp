#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "solver/algorithms.hpp"
#include "solver/tests/random_models.hpp"

using namespace heavesim;
using namespace heavesim::testmodels;

namespace {

struct Case {
  Model model;
  Eigen::VectorXd q, v, tau;
  std::vector<Force> f_ext;
};

Case randomCase(unsigned seed, bool depth_first) {
  std::mt19937 rng(seed);
  RandomTreeOptions opt;
  opt.nbodies = 4 + static_cast<int>(seed % 12);
  opt.depth_first = depth_first;
  Case c{randomTree(rng, opt), {}, {}, {}, {}};
  c.q = randomConfiguration(rng, c.model);
  c.v = randomVector(rng, c.model.nv, 2.0);
  c.tau = randomVector(rng, c.model.nv, 5.0);
  c.f_ext.assign(c.model.nbodies(), Force::Zero());
  for (int i = 1; i < c.model.nbodies(); ++i) c.f_ext[i] = randomVector(rng, 6, 3.0);
  return c;
}

bool hasNonDepthFirstOrder(const Model& m) {
  for (int i = 2; i < m.nbodies(); ++i)
    if (m.parent[i] != i - 1 && m.parent[i] != 0) return true;
  return false;
}

}  // namespace

TEST(Dynamics, RandomTreesCoverAllJointTypesAndOrders) {
  int counts[5] = {0, 0, 0, 0, 0};
  int non_dfs = 0;
  for (unsigned s = 0; s < 24; ++s) {
    const Case c = randomCase(s, s % 3 == 0);
    for (int i = 1; i < c.model.nbodies(); ++i) counts[static_cast<int>(c.model.joint[i].type)]++;
    non_dfs += hasNonDepthFirstOrder(c.model);
  }
  for (int k = 0; k < 5; ++k) EXPECT_GT(counts[k], 0) << jointTypeName(static_cast<JointType>(k));
  EXPECT_GE(non_dfs, 10);
}

TEST(Dynamics, AbaEqualsCrbaSolveOnRandomTrees) {
  for (unsigned s = 0; s < 24; ++s) {
    Case c = randomCase(s, s % 3 == 0);
    Data d(c.model);
    const Eigen::VectorXd qdd = aba(c.model, d, c.q, c.v, c.tau, c.f_ext.data());
    const Eigen::MatrixXd M = crba(c.model, d, c.q);
    const Eigen::VectorXd C = nonLinearEffects(c.model, d, c.q, c.v, c.f_ext.data());
    const Eigen::VectorXd qdd_crba = M.ldlt().solve(c.tau - C);
    EXPECT_LT((qdd - qdd_crba).norm(), 1e-10 * (1.0 + qdd_crba.norm())) << "seed " << s;
    // CRBA is symmetric and positive definite
    EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm());
    EXPECT_EQ(M.llt().info(), Eigen::Success);
  }
}

// A Data built without the mass matrix (cmd dynamics on large models) holds no nv x nv storage;
// crba sizes it when first called and gives the same matrix as a fully preallocated Data.
TEST(Dynamics, DataWithoutMassMatrixSizesItOnTheFirstCrba) {
  for (unsigned s = 0; s < 6; ++s) {
    Case c = randomCase(100 + s, s % 2 == 0);
    Data full(c.model), lean(c.model, false);
    EXPECT_EQ(lean.M.size(), 0);
    const Eigen::VectorXd qdd = aba(c.model, lean, c.q, c.v, c.tau);
    EXPECT_EQ(lean.M.size(), 0) << "aba needs no mass matrix";
    EXPECT_LT((qdd - aba(c.model, full, c.q, c.v, c.tau)).norm(), 1e-14 * (1.0 + qdd.norm()));
    const Eigen::MatrixXd M = crba(c.model, full, c.q);
    EXPECT_EQ(crba(c.model, lean, c.q), M) << "seed " << s;
    EXPECT_EQ(crba(c.model, lean, c.q), M) << "second call, seed " << s;
  }
}

TEST(Dynamics, RneaInvertsAba) {
  for (unsigned s = 100; s < 124; ++s) {
    Case c = randomCase(s, false);
    Data d(c.model);
    const Eigen::VectorXd qdd = aba(c.model, d, c.q, c.v, c.tau, c.f_ext.data());
    const Eigen::VectorXd tau = rnea(c.model, d, c.q, c.v, qdd, c.f_ext.data());
    EXPECT_LT((tau - c.tau).norm(), 1e-10 * (1.0 + c.tau.norm())) << "seed " << s;
  }
}

TEST(Dynamics, CrbaColumnsEqualRneaDifferences) {
  // M e_k = rnea(q, 0, e_k) - rnea(q, 0, 0): an independent check of CRBA against RNEA
  Case c = randomCase(7, false);
  Data d(c.model);
  const Eigen::MatrixXd M = crba(c.model, d, c.q);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(c.model.nv);
  const Eigen::VectorXd g = rnea(c.model, d, c.q, zero, zero);
  for (int k = 0; k < c.model.nv; ++k) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(c.model.nv, k);
    const Eigen::VectorXd col = rnea(c.model, d, c.q, zero, e) - g;
    EXPECT_LT((col - M.col(k)).norm(), 1e-11 * (1.0 + M.norm()));
  }
}

TEST(Dynamics, PointVelocitiesAndAccelerationsMatchFiniteDifferences) {
  for (unsigned s = 200; s < 210; ++s) {
    Case c = randomCase(s, false);
    Data d(c.model), dm(c.model), dp(c.model);
    const Eigen::VectorXd qdd = aba(c.model, d, c.q, c.v, c.tau, c.f_ext.data());
    forwardKinematics(c.model, d, c.q, c.v, qdd);
    const double h = 1e-5;
    Eigen::VectorXd qp(c.model.nq), qm(c.model.nq);
    // position -> velocity
    integrateConfiguration(c.model, c.q, c.v, h, qp);
    integrateConfiguration(c.model, c.q, c.v, -h, qm);
    forwardKinematics(c.model, dp, qp);
    forwardKinematics(c.model, dm, qm);
    const Vec3 r(0.2, -0.1, 0.3);
    for (int i = 1; i < c.model.nbodies(); ++i) {
      const Vec3 fd = (pointPosition(dp, i, r) - pointPosition(dm, i, r)) / (2 * h);
      const Vec3 an = pointVelocity(d, i, r);
      EXPECT_LT((fd - an).norm(), 1e-6 * (1.0 + an.norm())) << "seed " << s << " body " << i;
    }
    // velocity -> acceleration along q(t) with v(t) = v + qdd t (second order accurate)
    integrateConfiguration(c.model, c.q, c.v + 0.5 * h * qdd, h, qp);
    integrateConfiguration(c.model, c.q, c.v - 0.5 * h * qdd, -h, qm);
    forwardKinematics(c.model, dp, qp, c.v + h * qdd);
    forwardKinematics(c.model, dm, qm, c.v - h * qdd);
    for (int i = 1; i < c.model.nbodies(); ++i) {
      const Vec3 fd = (pointVelocity(dp, i, r) - pointVelocity(dm, i, r)) / (2 * h);
      const Vec3 an = pointAcceleration(d, i, r);
      EXPECT_LT((fd - an).norm(), 1e-5 * (1.0 + an.norm())) << "seed " << s << " body " << i;
    }
  }
}

TEST(Dynamics, ConfigurationRateMatchesIntegrateConfiguration) {
  Case c = randomCase(11, false);
  Eigen::VectorXd qdot(c.model.nq), qp(c.model.nq), qm(c.model.nq);
  configurationRate(c.model, c.q, c.v, qdot);
  const double h = 1e-6;
  integrateConfiguration(c.model, c.q, c.v, h, qp);
  integrateConfiguration(c.model, c.q, c.v, -h, qm);
  EXPECT_LT(((qp - qm) / (2 * h) - qdot).norm(), 1e-7 * (1.0 + qdot.norm()));
}

TEST(Dynamics, FreeFallAndAddedMass) {
  // a free body falls with g; with a non-gravitating added mass A33 it falls with m g / (m + A33)
  Model m;
  const double mass = 4.0, added = 1.5;
  const int b = m.addBody(0, Joint::free(), rigidInertia(mass, Vec3(0.1, 0.0, -0.2), Mat3::Identity()), "float");
  Data d(m);
  Eigen::VectorXd q = m.neutralConfiguration(), v = Eigen::VectorXd::Zero(6), tau = Eigen::VectorXd::Zero(6);
  const Quat qr(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  q.segment<4>(3) << qr.w(), qr.x(), qr.y(), qr.z();
  aba(m, d, q, v, tau);
  forwardKinematics(m, d, q, v, d.qdd);
  EXPECT_LT((pointAcceleration(d, b, Vec3(0.1, 0.0, -0.2)) - m.gravity).norm(), 1e-12);

  Model ma;
  const int ba = ma.addBody(0, Joint::free(), rigidInertia(mass, Vec3::Zero(), Mat3::Identity()), "float");
  Mat6 A = Mat6::Zero();
  A(5, 5) = added;  // body z
  ma.addAddedInertia(ba, A);
  Data da(ma);
  const Eigen::VectorXd q0 = ma.neutralConfiguration();  // body z = world z
  aba(ma, da, q0, v, tau);
  EXPECT_NEAR(da.qdd[5], mass * ma.gravity.z() / (mass + added), 1e-12);
  EXPECT_NEAR(da.qdd[3], 0.0, 1e-14);
  // RNEA agrees: the force to hold it still is the weight only
  const Eigen::VectorXd hold = rnea(ma, da, q0, v, Eigen::VectorXd::Zero(6));
  EXPECT_NEAR(hold[5], -mass * ma.gravity.z(), 1e-10);
  // potential energy counts the rigid mass only
  forwardKinematics(ma, da, q0, v);
  EXPECT_NEAR(potentialEnergy(ma, da), 0.0, 1e-14);
}

TEST(Dynamics, ExternalWorldForceEqualsJacobianTranspose) {
  // a world-frame point force on a random tree acts like J_p^T F (virtual work), J_p by FD
  Case c = randomCase(21, false);
  Data d(c.model);
  forwardKinematics(c.model, d, c.q);
  const int body = c.model.nbodies() - 1;
  const Vec3 r(0.3, 0.1, -0.2), F(1.0, -2.0, 0.5);
  std::vector<Force> fe(c.model.nbodies(), Force::Zero());
  fe[body] = pointForceToBody(d, body, r, F);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(c.model.nv);
  const Eigen::VectorXd g = rnea(c.model, d, c.q, zero, zero);
  const Eigen::VectorXd gf = rnea(c.model, d, c.q, zero, zero, fe.data());
  const Eigen::VectorXd JtF = g - gf;
  Data dp(c.model), dm(c.model);
  Eigen::VectorXd qp(c.model.nq), qm(c.model.nq);
  for (int k = 0; k < c.model.nv; ++k) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(c.model.nv, k);
    const double h = 1e-6;
    integrateConfiguration(c.model, c.q, e, h, qp);
    integrateConfiguration(c.model, c.q, e, -h, qm);
    forwardKinematics(c.model, dp, qp);
    forwardKinematics(c.model, dm, qm);
    const Vec3 J = (pointPosition(dp, body, r) - pointPosition(dm, body, r)) / (2 * h);
    EXPECT_NEAR(JtF[k], J.dot(F), 1e-7);
  }
}

TEST(Dynamics, PowerBalanceOfAba) {
  // d/dt (T + V) = v^T tau for the kernel's own accelerations (no external forces)
  Case c = randomCase(31, false);
  Data d(c.model);
  const Eigen::VectorXd qdd = aba(c.model, d, c.q, c.v, c.tau);
  const double h = 1e-6;
  auto energy = [&](double s) {
    Data e(c.model);
    Eigen::VectorXd qs(c.model.nq);
    integrateConfiguration(c.model, c.q, c.v + 0.5 * s * qdd, s, qs);
    forwardKinematics(c.model, e, qs, c.v + s * qdd);
    return kineticEnergy(c.model, e) + potentialEnergy(c.model, e);
  };
  const double dE = (energy(h) - energy(-h)) / (2 * h);
  EXPECT_NEAR(dE, c.v.dot(c.tau), 1e-5 * (1.0 + std::abs(dE)));
}

TEST(Dynamics, ModelRejectsBadInput) {
  Model m;
  EXPECT_THROW(m.addBody(3, Joint::fixed(), Mat6::Identity(), "x"), std::invalid_argument);
  EXPECT_THROW(Joint::revolute(Vec3::Zero()), std::invalid_argument);
  Mat6 asym = Mat6::Identity();
  asym(0, 1) = 1.0;
  EXPECT_THROW(m.addBody(0, Joint::fixed(), asym, "y"), std::invalid_argument);
  m.addBody(0, Joint::fixed(), Mat6::Identity(), "z");
  EXPECT_THROW(m.addBody(0, Joint::fixed(), Mat6::Identity(), "z"), std::invalid_argument);
}

TEST(Dynamics, TranslatingBaseActsAsPseudoGravity) {
  // a pendulum on a base accelerating upwards by a feels gravity g + a: same as a model with
  // gravity scaled, in ABA, RNEA and CRBA-based dynamics
  Model m;
  m.addBody(0, Joint::revolute(Vec3::UnitY()), rigidInertia(2.0, Vec3(0.3, 0, -1.0), Mat3::Identity() * 0.1), "p");
  m.addBody(1, Joint::prismatic(Vec3::UnitX()), rigidInertia(1.0, Vec3(0, 0, -0.2), Mat3::Identity() * 0.05), "s");
  Model mg = m;
  const Vec3 a_base(0.4, -0.1, 2.5);
  mg.gravity = m.gravity - a_base;
  Data d(m), dg(mg);
  d.base_acceleration = a_base;
  Eigen::VectorXd q(2), v(2), tau(2);
  q << 0.4, 0.2;
  v << -0.3, 0.7;
  tau << 1.0, -2.0;
  EXPECT_LT((aba(m, d, q, v, tau) - aba(mg, dg, q, v, tau)).norm(), 1e-13);
  EXPECT_LT((rnea(m, d, q, v, tau) - rnea(mg, dg, q, v, tau)).norm(), 1e-13);
  EXPECT_GT((aba(m, d, q, v, tau) - aba(m, dg, q, v, tau)).norm(), 0.1);  // and it matters
}

// CRBA against RNEA column by column at random states of random trees (every joint type), and
// the kinetic energy 1/2 v^T M v against the bodies' sum 1/2 v_i^T I_i v_i (an independent
// formulation of M): a mass matrix that is not the Hessian of the kinetic energy, or bias forces
// that do not belong to it, break energy conservation.
TEST(Dynamics, CrbaEqualsRneaAndKineticEnergyAtRandomStates) {
  for (unsigned s = 300; s < 316; ++s) {
    Case c = randomCase(s, s % 2 == 0);
    Data d(c.model);
    const Eigen::MatrixXd M = crba(c.model, d, c.q);
    const int nv = c.model.nv;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nv);
    const Eigen::VectorXd g = rnea(c.model, d, c.q, c.v, zero);
    const double scale = 1.0 + M.cwiseAbs().maxCoeff();
    for (int k = 0; k < nv; ++k) {
      const Eigen::VectorXd col = rnea(c.model, d, c.q, c.v, Eigen::VectorXd::Unit(nv, k)) - g;
      EXPECT_LT((col - M.col(k)).cwiseAbs().maxCoeff(), 1e-12 * scale) << "seed " << s << " column " << k;
    }
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-14 * scale) << "seed " << s;
    forwardKinematics(c.model, d, c.q, c.v);
    const double T = kineticEnergy(c.model, d);
    EXPECT_NEAR(0.5 * c.v.dot(M * c.v), T, 1e-12 * (1.0 + T)) << "seed " << s;
  }
}

// The bias forces and mass matrix on the tree with its fixed joints merged (biasForcesAndMass,
// used by ConstrainedMultibody) against RNEA and CRBA on the unmerged tree: random trees of every
// joint type (fixed joints welded to the world, to moving bodies and between them), external
// forces on every body, added inertia on some bodies (also welded ones), a translating base.
TEST(Dynamics, MergedFixedJointsGiveRneaBiasAndCrbaMass) {
  int merged_bodies = 0, world_welded = 0;
  for (unsigned s = 400; s < 424; ++s) {
    Case c = randomCase(s, s % 2 == 0);
    std::mt19937 rng(s);
    for (int i = 1; i < c.model.nbodies(); i += 3) {
      const Mat6 A = randomInertia(rng);
      c.model.addAddedInertia(i, 0.5 * (A + A.transpose()));
    }
    const FixedJointMerge merge(c.model);
    for (int i = 1; i < c.model.nbodies(); ++i) {
      merged_bodies += merge.mover[static_cast<size_t>(i)] != i && merge.mover[static_cast<size_t>(i)] > 0;
      world_welded += merge.mover[static_cast<size_t>(i)] == 0;
    }
    Data d(c.model), dm(c.model);
    d.base_acceleration = dm.base_acceleration = Vec3(0.3, -0.2, 1.1);
    const Eigen::VectorXd nle = nonLinearEffects(c.model, d, c.q, c.v, c.f_ext.data());
    const Eigen::MatrixXd M = crba(c.model, d, c.q);
    forwardKinematics(c.model, dm, c.q, c.v);
    biasForcesAndMass(c.model, merge, dm, c.f_ext.data());
    const double scale_f = 1.0 + nle.cwiseAbs().maxCoeff(), scale_m = 1.0 + M.cwiseAbs().maxCoeff();
    EXPECT_LT((dm.nle - nle).cwiseAbs().maxCoeff(), 1e-12 * scale_f) << "seed " << s;
    EXPECT_LT((dm.M - M).cwiseAbs().maxCoeff(), 1e-12 * scale_m) << "seed " << s;
  }
  EXPECT_GT(merged_bodies, 5);
  EXPECT_GT(world_welded, 2);
}
