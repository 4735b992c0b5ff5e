// Strict YAML input: every value read through InputNode knows its file, line, column and key
// path, so errors read `file:line:column: key.path: expected ..., got ...`. Unknown keys are
// errors (checkKeys). Used by the model-file and scenario loaders.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace heavesim {

/// Bad input: the message names file, line, column and key path.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

/// Limits of every YAML input read through InputNode (documented in docs/scenario.md): larger
/// files, deeper nesting are refused with an InputError; echoed values are cut to kMaxEchoChars.
inline constexpr size_t kMaxYamlBytes = 16u << 20;  // 16 MiB
inline constexpr int kMaxYamlDepth = 64;
inline constexpr size_t kMaxEchoChars = 80;

/// `text` cut to kMaxEchoChars characters (with its length) for an error message.
std::string truncateEcho(const std::string& text);

/// A file path given in an input file: a relative one is relative to `base_dir` (the input file's
/// directory; empty: the working directory). Returned absolute and lexically normal, so a scenario
/// written back (results' scenario.yaml, a sweep case's) reads the same file from anywhere.
std::string resolvePath(const std::string& value, const std::string& base_dir);

/// `text` as a YAML single-quoted scalar (reads back as `text` whatever it holds: ' #', ': ', ...).
std::string yamlQuoted(const std::string& text);

namespace detail {
struct YamlDocument;  ///< the parsed tree (yaml_input.cpp)
}

/// Strict YAML reading: one document per file, no key twice in a map (anywhere), at most
/// kMaxYamlBytes and kMaxYamlDepth levels; a directory is not a file. Anchors and aliases are
/// supported (an alias stands for its anchored node, marks included); an alias inside the node it
/// names is refused.
///
/// The file is read with yaml-cpp's event parser into a compact tree of our own, without yaml-cpp's
/// node graph (a third of YAML::Load's time, a fraction of its memory: bench/README.md, "Model
/// files at scale"). An InputNode is a cheap view of one node of that tree (shared, immutable).
class InputNode {
 public:
  /// Parses a file (throws InputError naming the file on I/O or syntax errors).
  static InputNode loadFile(const std::string& path);
  /// Parses text; `name` stands for the file in messages.
  static InputNode loadString(const std::string& text, const std::string& name);

  /// For `--set KEY=VALUE` options: a copy of this tree (a loaded root) with each VALUE (YAML text)
  /// set at its KEY (a dotted path of map keys; maps are created where a key is absent or empty);
  /// messages then name `name` as the file. InputError "--set KEY: ..." (`option` KEY) for a VALUE
  /// that is not YAML or a KEY that passes through a non-map. A KEY through an alias changes that path only
  /// (copy on write): the anchored node and the alias's other uses keep their values.
  InputNode withSettings(const std::vector<std::pair<std::string, std::string>>& key_values,
                         const std::string& name, const std::string& option = "--set") const;

  /// This node as YAML text (block style) that loadString reads back as the same tree: the same
  /// maps, lists, scalars and empty values in the same order. A node used at several places (an
  /// alias target) is written once with an anchor and aliased at its later uses, so shared
  /// subtrees stay shared and the text stays as small as the tree. Used by `heavesim sweep` to
  /// write each case's scenario after withSettings.
  std::string toYaml() const;

  bool isMap() const;
  bool isSequence() const;
  bool isScalar() const;
  bool has(const std::string& key) const;
  /// Required child: error "missing key" if absent.
  InputNode operator[](const std::string& key) const;
  std::optional<InputNode> optional(const std::string& key) const;
  /// Sequence elements.
  std::vector<InputNode> elements() const;
  /// Elements of a sequence, pairs of a map, 0 otherwise.
  size_t size() const;
  /// Fails on any key of this map not in `allowed`.
  void checkKeys(std::initializer_list<const char*> allowed) const;
  /// Keys of a map, in file order.
  std::vector<std::string> keys() const;

  double asDouble() const;
  /// A number in [lo, hi] (inclusive); `what` describes the range for the message.
  double asDouble(double lo, double hi) const;
  double asPositive() const;  ///< > 0
  /// An integer in [lo, hi]; also a number whose value is one in another notation (1e9, 2.0).
  long asInt(long lo, long hi) const;
  bool asBool() const;
  std::string asString() const;
  /// One of `choices`.
  std::string asChoice(std::initializer_list<const char*> choices) const;
  Eigen::Vector3d asVec3() const;
  std::vector<double> asDoubles() const;

  double get(const std::string& key, double fallback) const;

  /// `file:line:column: path: ` prefix for this node.
  std::string where() const;
  [[noreturn]] void fail(const std::string& expected) const;  ///< "expected <expected>, got <value>"
  [[noreturn]] void failMessage(const std::string& message) const;  ///< where() + message
  const std::string& path() const { return path_; }

 private:
  InputNode(std::shared_ptr<const detail::YamlDocument> doc, uint32_t item, std::string path);
  std::string describe() const;  ///< the value as written, for messages
  std::string keyOf(uint32_t key) const;  ///< a map key as text; InputError if not scalar
  std::string childPath(const std::string& key) const;
  uint32_t find(const std::string& key) const;  ///< the value item of `key`, kNone if absent
  std::shared_ptr<const detail::YamlDocument> doc_;
  uint32_t item_ = 0;
  std::string path_;
};

}  // namespace heavesim
