// The right-hand-side path allocates nothing: the kernel algorithms and MultibodySystem::rhs
// are run with a counting global operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "solver/multibody_system.hpp"
#include "solver/tests/random_models.hpp"

#include "solver/tests/alloc_counter.hpp"

using namespace heavesim;

namespace {
using Counting = heavesim::testutil::AllocationWindow;
}  // namespace

TEST(NoAllocation, KernelAlgorithmsAndRhs) {
  std::mt19937 rng(3);
  testmodels::RandomTreeOptions opt;
  opt.nbodies = 30;
  const Model model = testmodels::randomTree(rng, opt);
  Data d(model);
  const Eigen::VectorXd q = testmodels::randomConfiguration(rng, model);
  const Eigen::VectorXd v = testmodels::randomVector(rng, model.nv), tau = testmodels::randomVector(rng, model.nv);
  std::vector<Force> f(model.nbodies(), Force::Ones());
  Eigen::VectorXd qdot(model.nq), qout(model.nq), tau_p = tau;
  MultibodySystem sys(model);
  Eigen::VectorXd x = sys.state(q, v), xdot(sys.size());
  long n = 0;
  {
    Counting c;
    forwardKinematics(model, d, q, v, tau);
    aba(model, d, q, v, tau, f.data());
    rnea(model, d, q, v, tau, f.data());
    crba(model, d, q);
    nonLinearEffects(model, d, q, v, f.data());
    passiveJointForces(model, q, v, tau_p);
    configurationRate(model, q, v, qdot);
    integrateConfiguration(model, q, v, 0.01, qout);
    sys.rhs(0.0, x.data(), xdot.data());
    n = c.count();
  }
  EXPECT_EQ(n, 0);
  // the counter works: an allocation inside the window is seen
  {
    Counting c;
    Eigen::VectorXd* leak = new Eigen::VectorXd(3);
    n = c.count();
    delete leak;
  }
  EXPECT_GE(n, 1);
}
