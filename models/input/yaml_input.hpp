// Strict YAML input: every value read through InputNode knows its file, line, column and key
// path, so errors read `file:line:column: key.path: expected ..., got ...`. Unknown keys are
// errors (checkKeys). Used by the model-file and scenario loaders.
#pragma once

#include <initializer_list>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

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

/// Strict YAML reading: one document per file, no key twice in a map (anywhere), at most
/// kMaxYamlBytes and kMaxYamlDepth levels; a directory is not a file.
class InputNode {
 public:
  /// Parses a file (throws InputError naming the file on I/O or syntax errors).
  static InputNode loadFile(const std::string& path);
  /// Parses text; `name` stands for the file in messages.
  static InputNode loadString(const std::string& text, const std::string& name);

  InputNode(YAML::Node node, std::string path, std::shared_ptr<const std::string> file);

  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }
  bool has(const std::string& key) const;
  /// Required child: error "missing key" if absent.
  InputNode operator[](const std::string& key) const;
  std::optional<InputNode> optional(const std::string& key) const;
  /// Sequence elements.
  std::vector<InputNode> elements() const;
  size_t size() const { return node_.size(); }
  /// Fails on any key of this map not in `allowed`.
  void checkKeys(std::initializer_list<const char*> allowed) const;
  /// Keys of a map, in file order.
  std::vector<std::string> keys() const;

  double asDouble() const;
  /// A number in [lo, hi] (inclusive); `what` describes the range for the message.
  double asDouble(double lo, double hi) const;
  double asPositive() const;  ///< > 0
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
  const YAML::Node& raw() const { return node_; }

 private:
  std::string describe() const;  ///< the value as written, for messages
  std::string keyOf(const YAML::Node& key) const;  ///< a map key as text; InputError if not scalar
  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const std::string> file_;
};

}  // namespace heavesim
