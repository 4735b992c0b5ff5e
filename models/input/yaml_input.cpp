#include "models/input/yaml_input.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace heavesim {

namespace {
std::string prefix(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file + ": ";
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) + ": ";
}
std::string join(std::initializer_list<const char*> items) {
  std::string s;
  for (const char* k : items) s += (s.empty() ? "" : ", ") + std::string(k);
  return s;
}
}  // namespace

std::string truncateEcho(const std::string& text) {
  if (text.size() <= kMaxEchoChars) return text;
  return text.substr(0, kMaxEchoChars) + "... (" + std::to_string(text.size()) + " characters)";
}

namespace {
std::string formatNumber(double x) {
  std::ostringstream o;
  o.precision(12);
  o << x;
  return o.str();
}
}  // namespace

std::string InputNode::keyOf(const YAML::Node& key) const {
  if (!key.IsScalar())
    throw InputError(prefix(*file_, key.Mark()) + (path_.empty() ? "(top level)" : path_) +
                     ": expected a plain key name, got a " + (key.IsMap() ? "map" : key.IsSequence() ? "list" : "null") +
                     " as key");
  return key.Scalar();
}

InputNode::InputNode(YAML::Node node, std::string path, std::shared_ptr<const std::string> file)
    : node_(std::move(node)), path_(std::move(path)), file_(std::move(file)) {}

InputNode InputNode::loadFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, expected a YAML file");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxYamlBytes)
    throw InputError(path + ": " + std::to_string(size) + " bytes, more than the " + std::to_string(kMaxYamlBytes) +
                     " bytes accepted for a YAML input");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  std::stringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  return loadString(buf.str(), path);
}

namespace {
/// Refuses a key given twice in one map, anywhere in the tree (yaml-cpp keeps the first silently).
void checkDuplicateKeys(const YAML::Node& node, const std::string& file, const std::string& path, int depth) {
  if (depth > kMaxYamlDepth)
    throw InputError(prefix(file, node.Mark()) + (path.empty() ? "(top level)" : path) + ": nested more than " +
                     std::to_string(kMaxYamlDepth) + " levels deep");
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i)
      checkDuplicateKeys(node[i], file, path + "[" + std::to_string(i) + "]", depth + 1);
  } else if (node.IsMap()) {
    std::map<std::string, YAML::Mark> seen;
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
      const std::string child = path.empty() ? key : path + "." + key;
      if (kv.first.IsScalar()) {
        const auto [it, fresh] = seen.emplace(key, kv.first.Mark());
        if (!fresh)
          throw InputError(prefix(file, kv.first.Mark()) + child + ": duplicate key (first given at line " +
                           std::to_string(it->second.line + 1) + ")");
      }
      checkDuplicateKeys(kv.second, file, child, depth + 1);
    }
  }
}
}  // namespace

InputNode InputNode::loadString(const std::string& text, const std::string& name) {
  auto file = std::make_shared<const std::string>(name);
  if (text.size() > kMaxYamlBytes)
    throw InputError(name + ": " + std::to_string(text.size()) + " bytes, more than the " +
                     std::to_string(kMaxYamlBytes) + " bytes accepted for a YAML input");
  try {
    // a second document: a '---' line after content (YAML::LoadAll loops forever on some
    // malformed inputs, found by validation/fuzz_inputs_test.cpp, so the text is scanned)
    bool content = false;
    std::istringstream lines(text);
    int line_no = 0;
    for (std::string line; std::getline(lines, line);) {
      ++line_no;
      const bool marker = line.rfind("---", 0) == 0 && (line.size() == 3 || line[3] == ' ' || line[3] == '\r');
      if (marker && content)
        throw InputError(name + ":" + std::to_string(line_no) + ":1: a second YAML document ('---'): one document per file expected");
      const auto b = line.find_first_not_of(" \t\r");
      if (!marker && b != std::string::npos && line[b] != '#') content = true;
    }
    YAML::Node root = YAML::Load(text);
    if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    checkDuplicateKeys(root, name, "", 0);
    return InputNode(root, "", file);
  } catch (const YAML::ParserException& e) {
    throw InputError(prefix(name, e.mark) + "YAML syntax error: " + truncateEcho(e.msg));
  }
}

std::string InputNode::where() const {
  return prefix(*file_, node_.Mark()) + (path_.empty() ? "(top level)" : path_) + ": ";
}

std::string InputNode::describe() const {
  if (!node_.IsDefined()) return "nothing";
  if (node_.IsNull()) return "an empty value";
  if (node_.IsScalar()) return "'" + truncateEcho(node_.Scalar()) + "'";
  if (node_.IsSequence()) return "a list of " + std::to_string(node_.size());
  if (node_.IsMap()) return "a map";
  return "?";
}

void InputNode::fail(const std::string& expected) const {
  throw InputError(where() + "expected " + expected + ", got " + describe());
}
void InputNode::failMessage(const std::string& message) const { throw InputError(where() + message); }

bool InputNode::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

InputNode InputNode::operator[](const std::string& key) const {
  if (!node_.IsMap()) fail("a map with key '" + key + "'");
  const YAML::Node child = node_[key];
  const std::string child_path = path_.empty() ? key : path_ + "." + key;
  if (!child.IsDefined()) throw InputError(where() + "missing required key '" + key + "'");
  return InputNode(child, child_path, file_);
}

std::optional<InputNode> InputNode::optional(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return (*this)[key];
}

std::vector<InputNode> InputNode::elements() const {
  if (!node_.IsSequence()) fail("a list");
  std::vector<InputNode> out;
  for (size_t i = 0; i < node_.size(); ++i)
    out.emplace_back(node_[i], path_ + "[" + std::to_string(i) + "]", file_);
  return out;
}

std::vector<std::string> InputNode::keys() const {
  if (!node_.IsMap()) fail("a map");
  std::vector<std::string> k;
  for (const auto& kv : node_) k.push_back(keyOf(kv.first));
  return k;
}

void InputNode::checkKeys(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) fail("a map");
  for (const auto& kv : node_) {
    const std::string key = keyOf(kv.first);
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) {
      const std::string p = path_.empty() ? key : path_ + "." + key;
      throw InputError(prefix(*file_, kv.first.Mark()) + p + ": unknown key (expected one of: " + join(allowed) + ")");
    }
  }
}

double InputNode::asDouble() const {
  if (!node_.IsScalar()) fail("a number");
  double x = 0.0;
  if (!YAML::convert<double>::decode(node_, x) || !std::isfinite(x)) fail("a finite number");
  return x;
}

double InputNode::asDouble(double lo, double hi) const {
  const double x = asDouble();
  if (x < lo || x > hi) fail("a number in [" + formatNumber(lo) + ", " + formatNumber(hi) + "]");
  return x;
}

double InputNode::asPositive() const {
  const double x = asDouble();
  if (!(x > 0.0)) fail("a positive number");
  return x;
}

long InputNode::asInt(long lo, long hi) const {
  if (!node_.IsScalar()) fail("an integer");
  long x = 0;
  if (!YAML::convert<long>::decode(node_, x)) fail("an integer");
  if (x < lo || x > hi) fail("an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

bool InputNode::asBool() const {
  bool b = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, b)) fail("true or false");
  return b;
}

std::string InputNode::asString() const {
  if (!node_.IsScalar()) fail("a string");
  return node_.Scalar();
}

std::string InputNode::asChoice(std::initializer_list<const char*> choices) const {
  const std::string s = node_.IsScalar() ? node_.Scalar() : std::string();
  for (const char* c : choices)
    if (node_.IsScalar() && s == c) return s;
  fail("one of " + join(choices));
}

Eigen::Vector3d InputNode::asVec3() const {
  if (!node_.IsSequence() || node_.size() != 3) fail("a list of 3 numbers");
  const auto e = elements();
  return {e[0].asDouble(), e[1].asDouble(), e[2].asDouble()};
}

std::vector<double> InputNode::asDoubles() const {
  std::vector<double> v;
  for (const auto& e : elements()) v.push_back(e.asDouble());
  return v;
}

double InputNode::get(const std::string& key, double fallback) const {
  const auto n = optional(key);
  return n ? n->asDouble() : fallback;
}

}  // namespace heavesim
