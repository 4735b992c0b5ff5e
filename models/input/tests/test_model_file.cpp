#include <gtest/gtest.h>

#include "models/input/model_file.hpp"
#include "solver/algorithms.hpp"

using namespace heavesim;

namespace {
const char* kDoublePendulum = R"(gravity: [0, 0, -9.81]
bodies:
  - name: upper
    parent: world
    joint: {type: revolute, axis: [0, 1, 0]}
    mass: 2.0
    com: [0, 0, -0.5]
    inertia: [0.1, 0.1, 0.01, 0, 0, 0]
  - name: lower
    parent: upper
    joint: {type: revolute, axis: [0, 2, 0], position: [0, 0, -1], damping: 0.3}
    mass: 1.0
    com: [0, 0, -0.4]
)";

std::string errorOf(const std::string& yaml) {
  try {
    loadModelString(yaml, "m.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(ModelFile, LoadsADoublePendulumThatMatchesTheCApi) {
  const Model m = loadModelString(kDoublePendulum, "dp.yaml");
  ASSERT_EQ(m.nbodies(), 3);
  EXPECT_EQ(m.nv, 2);
  EXPECT_DOUBLE_EQ(m.gravity.z(), -9.81);
  EXPECT_DOUBLE_EQ(m.joint[2].damping, 0.3);
  EXPECT_NEAR(m.joint[2].axis.norm(), 1.0, 1e-15);

  Model c;
  c.gravity = Vec3(0, 0, -9.81);
  c.addBody(0, Joint::revolute(Vec3::UnitY()), rigidInertia(2.0, Vec3(0, 0, -0.5), Vec3(0.1, 0.1, 0.01).asDiagonal()));
  c.addBody(1, Joint::revolute(Vec3::UnitY(), SE3(Mat3::Identity(), Vec3(0, 0, -1))),
            rigidInertia(1.0, Vec3(0, 0, -0.4), Mat3::Zero()));
  Data d1(m), d2(c);
  Eigen::VectorXd q(2), v(2), tau(2);
  q << 0.3, -0.7;
  v << 0.1, 0.2;
  tau << 0.5, -0.1;
  EXPECT_LT((aba(m, d1, q, v, tau) - aba(c, d2, q, v, tau)).norm(), 1e-14);
  // the double pendulum's mass matrix in closed form (point mass lower link, l1 = 1)
  const Eigen::MatrixXd M = crba(m, d1, q);
  const double m11 = 0.1 + 2.0 * 0.25 + 1.0 * (1.0 + 0.16 + 2 * 0.4 * std::cos(q[1]));
  EXPECT_NEAR(M(0, 0), m11, 1e-12);
  EXPECT_NEAR(M(0, 1), 1.0 * (0.16 + 0.4 * std::cos(q[1])), 1e-12);
  EXPECT_NEAR(M(1, 1), 0.16, 1e-12);
}

TEST(ModelFile, ErrorsNameFileLineColumnAndKey) {
  // unknown key
  EXPECT_EQ(errorOf("bodies:\n  - name: a\n    parent: world\n    joint: {type: fixed}\n    mass: 1\n    colour: red\n"),
            "m.yaml:6:5: bodies[0].colour: unknown key (expected one of: name, parent, joint, mass, com, inertia, added_inertia)");
  // wrong type
  EXPECT_EQ(errorOf("bodies:\n  - name: a\n    parent: world\n    joint: {type: fixed}\n    mass: heavy\n"),
            "m.yaml:5:11: bodies[0].mass: expected a finite number, got 'heavy'");
  // physically impossible
  EXPECT_EQ(errorOf("bodies:\n  - name: a\n    parent: world\n    joint: {type: revolute, axis: [0, 0, 1]}\n    mass: -2\n"),
            "m.yaml:5:11: bodies[0].mass: expected a mass > 0 kg, got '-2'");
  EXPECT_EQ(errorOf("bodies:\n  - name: a\n    parent: world\n    joint: {type: revolute, axis: [0, 0, 0]}\n    mass: 1\n"),
            "m.yaml:4:35: bodies[0].joint.axis: expected a non-zero axis vector, got a list of 3");
  EXPECT_EQ(errorOf("bodies:\n  - name: a\n    parent: world\n    joint: {type: fixed}\n    mass: 1\n    inertia: [1, 1, 5, 0, 0, 0]\n"),
            "m.yaml:6:14: bodies[0].inertia: expected principal moments satisfying the triangle inequality (a physical body), got a list of 6");
  // unknown parent, joint type, missing key
  EXPECT_EQ(errorOf("bodies:\n  - name: a\n    parent: b\n    joint: {type: fixed}\n    mass: 1\n"),
            "m.yaml:3:13: bodies[0].parent: expected 'world' or the name of a body defined above, got 'b'");
  EXPECT_EQ(errorOf("bodies:\n  - name: a\n    parent: world\n    joint: {type: hinge}\n    mass: 1\n"),
            "m.yaml:4:19: bodies[0].joint.type: expected one of fixed, revolute, prismatic, spherical, free, got 'hinge'");
  EXPECT_EQ(errorOf("bodies:\n  - name: a\n    parent: world\n    mass: 1\n"),
            "m.yaml:2:5: bodies[0]: missing required key 'joint'");
  EXPECT_EQ(errorOf("bodies: [\n"), errorOf("bodies: [\n"));  // deterministic
  EXPECT_NE(errorOf("bodies: [\n").find("m.yaml:"), std::string::npos);
  EXPECT_NE(errorOf("bodies: [\n").find("YAML syntax error"), std::string::npos);
  EXPECT_EQ(errorOf("bodies:\n  - name: a\n    [x]: 1\n"),
            "m.yaml:3:5: bodies[0]: expected a plain key name, got a list as key");
  EXPECT_EQ(errorOf("gravity: [0, 0]\nbodies: []\n"), "m.yaml:1:10: gravity: expected a list of 3 numbers, got a list of 2");
}

TEST(ModelFile, MissingFileIsAnInputError) {
  EXPECT_THROW(loadModelFile("/nonexistent/model.yaml"), InputError);
}

// Issue 16: input that yaml-cpp accepts silently is refused by the shared YAML reader
// (models/yaml_input.hpp), for model files, scenarios and every other YAML input.
TEST(YamlInput, DuplicateKeysAreRefusedAnywhereInTheTree) {
  EXPECT_EQ(errorOf("gravity: [0, 0, -9.81]\ngravity: [0, 0, 0]\nbodies: []\n"),
            "m.yaml:2:1: gravity: duplicate key (first given at line 1)");
  EXPECT_EQ(errorOf("bodies:\n  - name: a\n    parent: world\n    joint: {type: revolute, axis: [0, 1, 0]}\n"
                    "    mass: 1.0\n    mass: -5\n"),
            "m.yaml:6:5: bodies[0].mass: duplicate key (first given at line 5)");
  EXPECT_EQ(errorOf("waves: {amplitude: 2, amplitude: 8}\n"), "m.yaml:1:23: waves.amplitude: duplicate key (first given at line 1)");
}

TEST(YamlInput, SecondDocumentDirectoryOversizeAndDeepNestingAreRefused) {
  EXPECT_EQ(errorOf("bodies: []\n---\nbodies: []\n"),
            "m.yaml:2:1: a second YAML document ('---'): one document per file expected");
  try {
    loadModelFile("/tmp");
    ADD_FAILURE() << "a directory was read as a model file";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/tmp: is a directory, expected a YAML file");
  }
  const std::string big = "name: '" + std::string(kMaxYamlBytes, 'x') + "'\n";
  EXPECT_NE(errorOf(big).find("bytes accepted for a YAML input"), std::string::npos) << errorOf(big).substr(0, 200);
  std::string deep = "bodies: []\nx: ";
  for (int k = 0; k < kMaxYamlDepth + 5; ++k) deep += "[";
  for (int k = 0; k < kMaxYamlDepth + 5; ++k) deep += "]";
  EXPECT_NE(errorOf(deep + "\n").find("levels deep"), std::string::npos) << errorOf(deep + "\n");
}

TEST(YamlInput, EchoedValuesAreTruncated) {
  const std::string huge(1 << 20, 'y');
  const std::string e = errorOf("gravity: " + huge + "\nbodies: []\n");
  EXPECT_LT(e.size(), 300u) << e.substr(0, 300);
  EXPECT_NE(e.find("(1048576 characters)"), std::string::npos) << e.substr(0, 300);
}

TEST(ModelFile, ImpossibleJointsAndInertiasAreRefused) {
  const std::string head = "bodies:\n  - name: a\n    parent: world\n";
  EXPECT_NE(errorOf(head + "    joint: {type: revolute, axis: [1e308, 1e308, 0]}\n    mass: 1\n")
                .find("bodies[0].joint.axis: expected an axis vector of finite length (its norm overflows)"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "    joint: {type: free}\n    mass: 1\n")
                .find("bodies[0].joint: a free joint's body needs a positive definite rotational inertia"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "    joint: {type: free}\n    mass: 1\n    inertia: [0, 0, 0, 0, 0, 0]\n")
                .find("bodies[0].inertia: a free joint's body needs"),
            std::string::npos);
  std::string neg = "    added_inertia: [";
  for (int k = 0; k < 36; ++k) neg += std::string(k ? ", " : "") + (k % 7 == 0 ? "-1" : "0");
  EXPECT_NE(errorOf(head + "    joint: {type: free}\n    mass: 1\n    inertia: [1, 1, 1, 0, 0, 0]\n" + neg + "]\n")
                .find("bodies[0].added_inertia: expected a positive semi-definite 6x6 matrix"),
            std::string::npos)
      << errorOf(head + "    joint: {type: free}\n    mass: 1\n    inertia: [1, 1, 1, 0, 0, 0]\n" + neg + "]\n");
}
