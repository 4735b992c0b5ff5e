#include "solver/tests/random_models.hpp"

namespace heavesim::testmodels {

namespace {
double uniform(std::mt19937& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
Vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 a(n(rng), n(rng), n(rng));
  return a.normalized();
}
Mat3 randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Quat(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}
}  // namespace

Eigen::VectorXd randomVector(std::mt19937& rng, int n, double scale) {
  Eigen::VectorXd v(n);
  for (int k = 0; k < n; ++k) v[k] = uniform(rng, -scale, scale);
  return v;
}

Mat6 randomInertia(std::mt19937& rng) {
  const double m = uniform(rng, 0.5, 3.0);
  const Vec3 c(uniform(rng, -0.3, 0.3), uniform(rng, -0.3, 0.3), uniform(rng, -0.3, 0.3));
  // random principal moments satisfying the triangle inequality, random principal axes
  const double a = uniform(rng, 0.05, 0.5), b = uniform(rng, 0.05, 0.5), d = uniform(rng, 0.05, 0.5);
  const Vec3 principal(b + d, a + d, a + b);
  const Mat3 Rp = randomRotation(rng);
  const Mat3 Ic = Rp * principal.asDiagonal() * Rp.transpose();
  return rigidInertia(m, c, Ic);
}

SE3 randomTransform(std::mt19937& rng, double scale) {
  const Vec3 axis = randomUnit(rng);
  return SE3(axisAngle(axis, uniform(rng, -3.0, 3.0)),
             Vec3(uniform(rng, -scale, scale), uniform(rng, -scale, scale), uniform(rng, -scale, scale)));
}

Model randomTree(std::mt19937& rng, const RandomTreeOptions& opt) {
  Model m;
  for (int i = 1; i <= opt.nbodies; ++i) {
    const int parent = opt.depth_first ? i - 1 : std::uniform_int_distribution<int>(0, i - 1)(rng);
    const SE3 X = randomTransform(rng, 0.5);
    Joint j;
    const int kind = opt.all_joint_types ? std::uniform_int_distribution<int>(0, 9)(rng) : 0;
    switch (kind) {
      case 0: case 1: case 2: case 3: j = Joint::revolute(randomUnit(rng), X); break;
      case 4: case 5: j = Joint::prismatic(randomUnit(rng), X); break;
      case 6: case 7: j = Joint::spherical(X); break;
      case 8: j = Joint::free(X); break;
      default: j = Joint::fixed(X); break;
    }
    m.addBody(parent, j, randomInertia(rng), "b" + std::to_string(i));
  }
  return m;
}

Model randomRevoluteChain(std::mt19937& rng, int n) {
  Model m;
  for (int i = 1; i <= n; ++i) {
    const SE3 X(randomRotation(rng), Vec3(uniform(rng, -0.5, 0.5), uniform(rng, -0.5, 0.5), 0.5));
    m.addBody(i - 1, Joint::revolute(randomUnit(rng), X), randomInertia(rng), "link" + std::to_string(i));
  }
  return m;
}

Eigen::VectorXd randomConfiguration(std::mt19937& rng, const Model& model) {
  Eigen::VectorXd q = randomVector(rng, model.nq, 2.0);
  for (int i = 1; i < model.nbodies(); ++i) {
    int qq = -1;
    if (model.joint[i].type == JointType::Spherical) qq = model.idx_q[i];
    if (model.joint[i].type == JointType::Free) qq = model.idx_q[i] + 3;
    if (qq >= 0) q.segment<4>(qq).normalize();
  }
  return q;
}

}  // namespace heavesim::testmodels
