#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <cstring>

#include <yaml-cpp/yaml.h>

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

// The reader builds its own tree from yaml-cpp's parser events (no yaml-cpp node graph); these
// check what that tree must keep from YAML: anchors and aliases, the strict checks through them,
// and numbers read exactly as yaml-cpp's conversions read them.
TEST(YamlInput, AnchorsAndAliasesStandForTheirNode) {
  // an alias used for the second body's joint and centre of mass: the same model as written out
  const std::string body_a = "  - {name: a, parent: world, joint: &j {type: revolute, axis: [0, 0, 1]}, mass: 1, com: &c [0, 0, -0.5]}\n";
  const Model plain = loadModelString("bodies:\n" + body_a +
                                      "  - {name: b, parent: a, joint: {type: revolute, axis: [0, 0, 1]}, mass: 2, com: [0, 0, -0.5]}\n");
  const Model aliased = loadModelString("bodies:\n" + body_a + "  - {name: b, parent: a, joint: *j, mass: 2, com: *c}\n");
  ASSERT_EQ(aliased.nv, 2);
  for (int i = 1; i < plain.nbodies(); ++i) {
    EXPECT_EQ(aliased.inertia[i], plain.inertia[i]) << i;
    EXPECT_EQ(aliased.joint[i].axis, plain.joint[i].axis) << i;
  }
  // errors in an aliased node point at the anchored node
  const std::string e =
      errorOf("bodies:\n  - {name: &n a, parent: world, joint: {type: fixed}, mass: 1}\n  - {name: *n, parent: a, joint: {type: fixed}, mass: 1}\n");
  EXPECT_EQ(e.rfind("m.yaml:2:", 0), 0u) << e;
  EXPECT_NE(e.find("bodies[1].name: expected a unique body name other than 'world', got 'a'"), std::string::npos) << e;
}

TEST(YamlInput, RecursiveAliasesAndDeepNestingThroughAliasesAreRefused) {
  EXPECT_EQ(errorOf("bodies: []\nx: &a [1, *a]\n"),
            "m.yaml:2:11: x[1]: an alias inside the node its anchor names (a recursive structure)");
  // 40 levels anchored, then used 40 levels deep: 80 levels in the tree
  std::string deep = "bodies: []\nx: &d ";
  for (int k = 0; k < 40; ++k) deep += "[";
  for (int k = 0; k < 40; ++k) deep += "]";
  deep += "\ny: ";
  for (int k = 0; k < 40; ++k) deep += "[";
  deep += "*d";
  for (int k = 0; k < 40; ++k) deep += "]";
  const std::string e = errorOf(deep + "\n");
  EXPECT_NE(e.find("m.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("levels deep"), std::string::npos) << e;
  EXPECT_NE(errorOf("bodies: []\nx: *nowhere\n").find("m.yaml:2:"), std::string::npos);
}

TEST(YamlInput, DuplicateKeysAreFoundInLargeMapsToo) {
  // more keys than the reader compares one by one: it then looks keys up in a hash index
  std::string m;
  for (int k = 0; k < 30; ++k) m += "k" + std::to_string(k) + ": 1\n";
  EXPECT_EQ(errorOf(m + "k5: 2\n"), "m.yaml:31:1: k5: duplicate key (first given at line 6)");
  EXPECT_EQ(errorOf("a:\n  b:\n" + std::string("    - {x: 1, y: 2, x: 3}\n")),
            "m.yaml:3:20: a.b[0].x: duplicate key (first given at line 3)");
  EXPECT_NE(errorOf(m + "bodies: []\n").find("unknown key"), std::string::npos) << errorOf(m + "bodies: []\n");
}

TEST(YamlInput, NumbersAreReadAsYamlCppReadsThem) {
  const std::vector<std::string> texts = {
      "1", "-2.5", "+3", ".5", "-.5", "5.", "1e3", "1E-3", "+1.5e+2", "-0", "0", "007", "0x1A", "010", "1e400",
      "-1e400", "4.9e-324", "1e-400", "1_000", " 5", "5 ", ".inf", "-.inf", ".nan", "nan", "inf", "1e", "--1", "0.1",
      "123456789012345678901234567890", "9223372036854775807", "9223372036854775808", "-9223372036854775808",
      "0.30000000000000004", "2.2250738585072014e-308", "1.7976931348623157e308", "1.7976931348623159e308", "", "e5"};
  std::string list = "values:\n";
  for (const std::string& t : texts) list += "  - '" + t + "'\n";
  const InputNode root = InputNode::loadString(list, "n.yaml");
  const std::vector<InputNode> values = root["values"].elements();
  ASSERT_EQ(values.size(), texts.size());
  for (size_t k = 0; k < texts.size(); ++k) {
    double want = 0.0;
    const bool double_ok = YAML::convert<double>::decode(YAML::Node(texts[k]), want) && std::isfinite(want);
    try {
      const double got = values[k].asDouble();
      EXPECT_TRUE(double_ok) << "'" << texts[k] << "' read as " << got;
      EXPECT_EQ(std::memcmp(&got, &want, sizeof got), 0) << "'" << texts[k] << "': " << got << " vs " << want;
    } catch (const InputError&) {
      EXPECT_FALSE(double_ok) << "'" << texts[k] << "' refused, yaml-cpp reads " << want;
    }
    // integers as yaml-cpp reads them, and numbers of integer value in any notation (1e3, 2.0)
    long want_int = 0;
    bool int_ok = YAML::convert<long>::decode(YAML::Node(texts[k]), want_int);
    if (!int_ok && double_ok && want == std::trunc(want) && std::fabs(want) < 0x1p63) {
      int_ok = true;
      want_int = static_cast<long>(want);
    }
    try {
      EXPECT_EQ(values[k].asInt(LONG_MIN, LONG_MAX), want_int) << "'" << texts[k] << "'";
      EXPECT_TRUE(int_ok) << "'" << texts[k] << "'";
    } catch (const InputError&) {
      EXPECT_FALSE(int_ok) << "'" << texts[k] << "' refused, yaml-cpp reads " << want_int;
    }
  }
}

TEST(YamlInput, LongChainsLoadInFileOrder) {
  std::string m = "bodies:\n";
  const int n = 2000;
  for (int k = 0; k < n; ++k)
    m += "  - name: b" + std::to_string(k) + "\n    parent: " + (k ? "b" + std::to_string(k - 1) : std::string("world")) +
         "\n    joint: {type: prismatic, axis: [0, 0, 1]}\n    mass: " + std::to_string(k + 1) + "\n";
  const Model model = loadModelString(m, "chain.yaml");
  ASSERT_EQ(model.nv, n);
  for (int i = 1; i <= n; i += 499) {
    EXPECT_EQ(model.parent[i], i - 1);
    EXPECT_EQ(model.name[i], "b" + std::to_string(i - 1));
    EXPECT_EQ(model.mass[i], i);
  }
}

// toYaml (what `heavesim sweep` writes for each case) reads back as the same tree: scalars that
// plain YAML would read otherwise stay scalars, empty values stay empty, key order is kept, and a
// shared subtree is written once (anchored), not once per use.
TEST(YamlInput, ToYamlReadsBackAsTheSameTree) {
  const InputNode n = InputNode::loadString(
      "z: 1\na: {s: 'null', e: '', t: \"two\\nlines\", n: ~, k: [1, 'x: y', {p: q}]}\nb: &b {c: 1.5e-3}\nd: *b\n", "t.yaml");
  const InputNode back = InputNode::loadString(n.toYaml(), "back.yaml");
  EXPECT_EQ(back.keys(), (std::vector<std::string>{"z", "a", "b", "d"}));
  EXPECT_EQ(back["a"]["s"].asString(), "null");
  EXPECT_EQ(back["a"]["e"].asString(), "");
  EXPECT_EQ(back["a"]["t"].asString(), "two\nlines");
  EXPECT_FALSE(back["a"]["n"].isScalar() || back["a"]["n"].isMap() || back["a"]["n"].isSequence());
  EXPECT_EQ(back["a"]["k"].elements()[1].asString(), "x: y");
  EXPECT_EQ(back["a"]["k"].elements()[2]["p"].asString(), "q");
  EXPECT_EQ(back["d"]["c"].asString(), "1.5e-3");
  EXPECT_EQ(back.toYaml(), n.toYaml());
  // four levels of ten aliases each over a list of ten: 10^5 scalars in the tree, a few lines of text
  std::string bomb = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int l = 1; l <= 4; ++l) {
    bomb += "l" + std::to_string(l) + ": &l" + std::to_string(l) + " [";
    for (int k = 0; k < 10; ++k) bomb += (k ? ", *l" : "*l") + std::to_string(l - 1);
    bomb += "]\n";
  }
  const std::string text = InputNode::loadString(bomb, "bomb.yaml").toYaml();
  EXPECT_LT(text.size(), 2 * bomb.size()) << text;
  EXPECT_EQ(InputNode::loadString(text, "back.yaml")["l4"].elements()[9].elements()[9].elements()[9].elements()[9].elements()[9].asString(),
            "x");
}

// A --set override changes the value at its key path only (docs/scenario.md): through an alias it
// does not reach the anchored node, so the anchor and the alias's other uses keep their values.
TEST(YamlInput, SettingsUnderAnAliasChangeThatPathOnly) {
  const InputNode base = InputNode::loadString("a: &m {p: 1, q: {r: 2}}\nb: *m\nc: [*m]\n", "s.yaml");
  const InputNode s = base.withSettings({{"a.p", "5"}, {"b.q.r", "7"}, {"b.x", "new"}}, "s.yaml with --set");
  EXPECT_EQ(s["a"]["p"].asDouble(), 5.0);
  EXPECT_EQ(s["a"]["q"]["r"].asDouble(), 2.0);
  EXPECT_FALSE(s["a"].has("x"));
  EXPECT_EQ(s["b"]["p"].asDouble(), 1.0);
  EXPECT_EQ(s["b"]["q"]["r"].asDouble(), 7.0);
  EXPECT_EQ(s["b"]["x"].asString(), "new");
  const InputNode c0 = s["c"].elements()[0];
  EXPECT_EQ(c0["p"].asDouble(), 1.0);
  EXPECT_EQ(c0["q"]["r"].asDouble(), 2.0);
  EXPECT_EQ(c0.keys(), (std::vector<std::string>{"p", "q"}));
  // the untouched alias still reports at the anchor; the loaded tree itself is not changed
  EXPECT_EQ(c0["q"]["r"].where(), "s.yaml with --set:1:21: c[0].q.r: ");
  EXPECT_EQ(base["a"]["p"].asDouble(), 1.0);
  EXPECT_EQ(base["b"]["q"]["r"].asDouble(), 2.0);
  // a whole aliased map replaced at one use: the other uses keep the anchored map
  const InputNode w = base.withSettings({{"b", "{p: 3}"}}, "w");
  EXPECT_EQ(w["b"].keys(), (std::vector<std::string>{"p"}));
  EXPECT_EQ(w["a"]["q"]["r"].asDouble(), 2.0);
  EXPECT_EQ(InputNode::loadString(w.toYaml(), "back")["c"].elements()[0]["q"]["r"].asDouble(), 2.0);
}

// An override's key path has no empty part (`--set .x`, `--param a..b`): refused naming the option.
TEST(YamlInput, SettingsWithAnEmptyKeyPartAreRefused) {
  const InputNode base = InputNode::loadString("a: {p: 1}\n", "s.yaml");
  for (const char* key : {".p", "a..p", "a.", ""}) {
    try {
      (void)base.withSettings({{key, "2"}}, "s.yaml with --set", "--param");
      ADD_FAILURE() << "accepted '" << key << "'";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), std::string("--param ") + key + ": expected dot-separated non-empty keys (e.g. waves.amplitude)");
    }
  }
}
