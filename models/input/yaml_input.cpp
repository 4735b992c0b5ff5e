#include "models/input/yaml_input.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <streambuf>
#include <string_view>
#include <unordered_map>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

namespace heavesim {

std::string yamlQuoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string resolvePath(const std::string& value, const std::string& base_dir) {
  if (value.empty()) return value;
  const std::filesystem::path p(value);
  const std::filesystem::path full = p.is_relative() && !base_dir.empty() ? std::filesystem::path(base_dir) / p : p;
  return std::filesystem::absolute(full).lexically_normal().string();
}

namespace detail {

/// One node of a parsed document. Containers list their children in YamlDocument::children:
/// a sequence its elements, a map its pairs as key, value, key, value, ... (in file order).
struct YamlItem {
  enum class Kind : uint8_t { Null, Scalar, Sequence, Map };
  Kind kind = Kind::Null;
  bool closed = false;      ///< its end event was seen (an alias to an open container is refused)
  int32_t line = -1;        ///< 0-based; -1: no mark (made by withSettings)
  int32_t column = -1;
  uint32_t first = 0;       ///< Scalar: offset in YamlDocument::text; containers: in children
  uint32_t count = 0;       ///< Scalar: length; Sequence: elements; Map: pairs
  uint32_t height = 0;      ///< levels below it (0 for a scalar), for the depth limit of aliases
  /// Entries in YamlDocument::children from `first` (a map's: two per pair).
  uint32_t childCount() const { return kind == Kind::Map ? 2 * count : kind == Kind::Sequence ? count : 0; }
};

struct YamlDocument {
  std::string file;  ///< names the file in messages
  std::vector<YamlItem> items;
  std::vector<uint32_t> children;
  std::string text;  ///< every scalar, one after the other
  uint32_t root = 0;

  std::string_view scalar(const YamlItem& it) const { return std::string_view(text).substr(it.first, it.count); }
  std::string_view scalar(uint32_t i) const { return scalar(items[i]); }
  bool isScalar(uint32_t i) const { return items[i].kind == YamlItem::Kind::Scalar; }
  /// Appends an item (a container: empty until its children are set); returns its index.
  uint32_t add(YamlItem::Kind kind, int32_t line = -1, int32_t column = -1) {
    YamlItem it;
    it.kind = kind;
    it.closed = kind == YamlItem::Kind::Null || kind == YamlItem::Kind::Scalar;
    it.line = line;
    it.column = column;
    items.push_back(it);
    return static_cast<uint32_t>(items.size() - 1);
  }
  uint32_t add(YamlItem::Kind kind, const YAML::Mark& mark) { return add(kind, mark.line, mark.column); }  // null mark: -1, -1
  /// Appends a scalar item of text `value`; returns its index.
  uint32_t addScalar(std::string_view value, int32_t line = -1, int32_t column = -1) {
    const uint32_t i = add(YamlItem::Kind::Scalar, line, column);
    items[i].first = static_cast<uint32_t>(text.size());
    items[i].count = static_cast<uint32_t>(value.size());
    text += value;
    return i;
  }
  /// The index of the first pair of map item `map` whose key is the scalar `key`; the map's
  /// number of pairs if there is none.
  uint32_t pairOf(uint32_t map, std::string_view key) const {
    const YamlItem& it = items[map];
    for (uint32_t p = 0; p < it.count; ++p) {
      const uint32_t k = children[it.first + 2 * p];
      if (isScalar(k) && scalar(k) == key) return p;
    }
    return it.count;
  }
  /// The value item of `key` in item `i`; kNone if `i` is not a map or has no such key.
  uint32_t valueOf(uint32_t i, std::string_view key) const;
};

}  // namespace detail

using detail::YamlDocument;
using detail::YamlItem;

namespace {
constexpr uint32_t kNone = ~uint32_t{0};
}  // namespace

uint32_t YamlDocument::valueOf(uint32_t i, std::string_view key) const {
  if (items[i].kind != YamlItem::Kind::Map) return kNone;
  const uint32_t p = pairOf(i, key);
  return p < items[i].count ? children[items[i].first + 2 * p + 1] : kNone;
}

namespace {

std::string prefix(const std::string& file, int line, int column) {
  if (line < 0) return file + ": ";
  return file + ":" + std::to_string(line + 1) + ":" + std::to_string(column + 1) + ": ";
}
std::string prefix(const std::string& file, const YAML::Mark& mark) {
  return mark.is_null() ? prefix(file, -1, -1) : prefix(file, mark.line, mark.column);
}
std::string prefix(const YamlDocument& doc, uint32_t i) { return prefix(doc.file, doc.items[i].line, doc.items[i].column); }
std::string shown(const std::string& path) { return path.empty() ? "(top level)" : path; }
std::string join(std::initializer_list<const char*> items) {
  std::string s;
  for (const char* k : items) s += (s.empty() ? "" : ", ") + std::string(k);
  return s;
}

/// An input stream over text that is not copied.
class ViewBuffer : public std::streambuf {
 public:
  explicit ViewBuffer(std::string_view text) {
    char* b = const_cast<char*>(text.data());
    setg(b, b, b + text.size());
  }
};

/// Builds a YamlDocument from yaml-cpp's parser events, checking on the way what yaml-cpp does not:
/// a key given twice in one map and nesting deeper than kMaxYamlDepth (first such fault in file order).
class TreeBuilder : public YAML::EventHandler {
 public:
  /// `base_path`: the key path of the parsed value in messages (empty for a file).
  TreeBuilder(YamlDocument& doc, std::string base_path) : doc_(doc), base_path_(std::move(base_path)) {}

  /// The root item, kNone if the text had no node.
  uint32_t root() const { return root_; }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    attach(doc_.add(YamlItem::Kind::Null, mark), mark, 0);
    remember(anchor);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
    const uint32_t i = doc_.addScalar(value, mark.line, mark.column);
    attach(i, mark, 0);
    remember(anchor);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (anchor >= anchors_.size() || anchors_[anchor] == kNone)
      throw InputError(prefix(doc_.file, mark) + shown(pendingPath()) + ": an alias to an unknown anchor");
    const uint32_t target = anchors_[anchor];
    if (!doc_.items[target].closed)
      throw InputError(prefix(doc_.file, mark) + shown(pendingPath()) +
                       ": an alias inside the node its anchor names (a recursive structure)");
    attach(target, mark, doc_.items[target].height);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(doc_.add(YamlItem::Kind::Sequence, mark), mark);
    remember(anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(doc_.add(YamlItem::Kind::Map, mark), mark);
    remember(anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Open {
    uint32_t item = 0;
    std::vector<uint32_t> kids;  ///< children so far (maps: key, value, ...)
    /// key text -> key item, built once a map has more keys than a linear search should scan
    std::unordered_map<std::string, uint32_t> key_index;
  };

  /// The key path of the node about to be attached to the innermost open container.
  std::string pendingPath() const {
    std::string p = base_path_;
    for (size_t l = 0; l < depth_; ++l) {
      const Open& o = stack_[l];
      // the child on the way: an open container is already among the kids, the pending node not yet
      const size_t pos = l + 1 < depth_ ? o.kids.size() - 1 : o.kids.size();
      if (doc_.items[o.item].kind == YamlItem::Kind::Sequence) {
        p += '[';
        p += std::to_string(pos);
        p += ']';
      } else if (pos % 2 == 1) {  // a value: named by its key (a key itself adds nothing)
        const uint32_t k = o.kids[pos - 1];
        const std::string key = doc_.isScalar(k) ? std::string(doc_.scalar(k)) : std::string();
        p += p.empty() ? key : "." + key;
      }
    }
    return p;
  }

  void remember(YAML::anchor_t anchor) {
    if (anchor == YAML::NullAnchor) return;
    if (anchors_.size() <= anchor) anchors_.resize(anchor + 1, kNone);
    anchors_[anchor] = last_;
  }

  /// Adds item `i` (whose subtree is `height` levels deep) to the innermost open container.
  void attach(uint32_t i, const YAML::Mark& mark, uint32_t height) {
    last_ = i;
    if (depth_ + height > static_cast<size_t>(kMaxYamlDepth))
      throw InputError(prefix(doc_.file, mark) + shown(pendingPath()) + ": nested more than " +
                       std::to_string(kMaxYamlDepth) + " levels deep");
    if (depth_ == 0) {
      root_ = i;
      return;
    }
    Open& o = stack_[depth_ - 1];
    if (doc_.items[o.item].kind == YamlItem::Kind::Map && o.kids.size() % 2 == 0 && doc_.isScalar(i))
      checkNewKey(o, i, mark);
    o.kids.push_back(i);
  }

  /// Refuses a key given twice in one map (yaml-cpp keeps the first silently).
  void checkNewKey(Open& o, uint32_t key, const YAML::Mark& mark) {
    constexpr size_t kLinear = 16;  // pairs searched linearly before a hash index is built
    const std::string_view text = doc_.scalar(key);
    uint32_t first = kNone;
    const size_t pairs = o.kids.size() / 2;
    if (pairs < kLinear) {
      for (size_t k = 0; k < o.kids.size(); k += 2)
        if (doc_.isScalar(o.kids[k]) && doc_.scalar(o.kids[k]) == text) first = o.kids[k];
    } else {
      if (o.key_index.empty())
        for (size_t k = 0; k < o.kids.size(); k += 2)
          if (doc_.isScalar(o.kids[k])) o.key_index.emplace(std::string(doc_.scalar(o.kids[k])), o.kids[k]);
      const auto [it, fresh] = o.key_index.emplace(std::string(text), key);
      if (!fresh) first = it->second;
    }
    if (first == kNone) return;
    std::string path = pendingPath();
    path += path.empty() ? std::string(text) : "." + std::string(text);
    throw InputError(prefix(doc_.file, mark) + path + ": duplicate key (first given at line " +
                     std::to_string(doc_.items[first].line + 1) + ")");
  }

  void open(uint32_t i, const YAML::Mark& mark) {
    attach(i, mark, 0);
    if (stack_.size() <= depth_) stack_.emplace_back();
    Open& o = stack_[depth_++];
    o.item = i;
    o.kids.clear();
    o.key_index.clear();
  }

  void close() {
    Open& o = stack_[--depth_];
    YamlItem& it = doc_.items[o.item];
    it.first = static_cast<uint32_t>(doc_.children.size());
    it.count = static_cast<uint32_t>(it.kind == YamlItem::Kind::Map ? o.kids.size() / 2 : o.kids.size());
    uint32_t h = 0;
    for (uint32_t k : o.kids) h = std::max(h, doc_.items[k].height + 1);
    it.height = h;
    it.closed = true;
    doc_.children.insert(doc_.children.end(), o.kids.begin(), o.kids.end());
  }

  YamlDocument& doc_;
  std::string base_path_;
  std::vector<Open> stack_;  ///< open containers, [0, depth_) in use (kept for their capacity)
  size_t depth_ = 0;
  std::vector<uint32_t> anchors_;  ///< anchor id -> item
  uint32_t root_ = kNone;
  uint32_t last_ = kNone;
};

/// Parses `text` into `doc` (appending items); returns its root item, kNone if it holds no node.
/// Throws InputError on a duplicate key or deep nesting, YAML::ParserException on a syntax error.
uint32_t parseInto(YamlDocument& doc, std::string_view text, const std::string& base_path) {
  doc.text.reserve(doc.text.size() + text.size());  // scalars are about as long as the text
  ViewBuffer buffer(text);
  std::istream in(&buffer);
  YAML::Parser parser(in);
  TreeBuilder builder(doc, base_path);
  parser.HandleNextDocument(builder);
  return builder.root();
}

/// A scalar `s` as a T the way yaml-cpp's convert<T> reads it: a fast path for plain decimal
/// numbers (std::from_chars, which rounds as the stream yaml-cpp uses does), yaml-cpp otherwise.
template <class T>
bool decodeNumber(std::string_view s, T& x) {
  size_t k = 0;
  if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
  const size_t digits_from = k;
  while (k < s.size() && s[k] >= '0' && s[k] <= '9') ++k;
  bool plain = k > digits_from;
  if constexpr (std::is_integral_v<T>) {
    // a leading 0 is octal for yaml-cpp's stream (its base is not fixed): left to it
    plain = plain && k == s.size() && (s[digits_from] != '0' || k == digits_from + 1);
  } else {
    size_t fraction = 0;
    if (k < s.size() && s[k] == '.') {
      const size_t f0 = ++k;
      while (k < s.size() && s[k] >= '0' && s[k] <= '9') ++k;
      fraction = k - f0;
    }
    plain = (plain || fraction > 0);
    if (plain && k < s.size() && (s[k] == 'e' || s[k] == 'E')) {
      ++k;
      if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
      const size_t e0 = k;
      while (k < s.size() && s[k] >= '0' && s[k] <= '9') ++k;
      plain = k > e0;
    }
    plain = plain && k == s.size();
  }
  if (plain) {
    const char* b = s.data() + (s[0] == '+' ? 1 : 0);
    const auto r = std::from_chars(b, s.data() + s.size(), x);
    if (r.ec == std::errc() && r.ptr == s.data() + s.size()) return true;
  }
  return YAML::convert<T>::decode(YAML::Node(std::string(s)), x);
}

/// A copy of `src`'s subtree `i` into `dst` (for withSettings); returns its index in `dst`.
uint32_t importTree(YamlDocument& dst, const YamlDocument& src, uint32_t i) {
  // an alias (a shared subtree) is copied once per use: aliases cannot nest deeper than the depth limit
  const YamlItem& s = src.items[i];
  if (s.kind == YamlItem::Kind::Scalar) return dst.addScalar(src.scalar(s), s.line, s.column);
  dst.items.push_back(s);
  const uint32_t d = static_cast<uint32_t>(dst.items.size() - 1);
  if (s.kind == YamlItem::Kind::Null) return d;
  const uint32_t n = s.childCount();
  std::vector<uint32_t> kids(n);
  for (uint32_t k = 0; k < n; ++k) kids[k] = importTree(dst, src, src.children[s.first + k]);
  dst.items[d].first = static_cast<uint32_t>(dst.children.size());
  dst.children.insert(dst.children.end(), kids.begin(), kids.end());
  return d;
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

InputNode::InputNode(std::shared_ptr<const YamlDocument> doc, uint32_t item, std::string path)
    : doc_(std::move(doc)), item_(item), path_(std::move(path)) {}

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

InputNode InputNode::loadString(const std::string& text, const std::string& name) {
  if (text.size() > kMaxYamlBytes)
    throw InputError(name + ": " + std::to_string(text.size()) + " bytes, more than the " +
                     std::to_string(kMaxYamlBytes) + " bytes accepted for a YAML input");
  // a second document: a '---' line after content (YAML::LoadAll loops forever on some malformed
  // inputs, found by validation/fuzz_inputs_test.cpp, so the text is scanned, not parsed twice)
  bool content = false;
  int line_no = 0;
  for (size_t b = 0; b < text.size();) {
    const size_t e = std::min(text.find('\n', b), text.size());
    const std::string_view line(text.data() + b, e - b);
    b = e + 1;
    ++line_no;
    const bool marker = line.substr(0, 3) == "---" && (line.size() == 3 || line[3] == ' ' || line[3] == '\r');
    if (marker && content)
      throw InputError(name + ":" + std::to_string(line_no) + ":1: a second YAML document ('---'): one document per file expected");
    const auto f = line.find_first_not_of(" \t\r");
    if (!marker && f != std::string_view::npos && line[f] != '#') content = true;
  }
  auto doc = std::make_shared<YamlDocument>();
  doc->file = name;
  try {
    doc->root = parseInto(*doc, text, "");
  } catch (const YAML::ParserException& e) {
    throw InputError(prefix(name, e.mark) + "YAML syntax error: " + truncateEcho(e.msg));
  }
  if (doc->root == kNone || doc->items[doc->root].kind == YamlItem::Kind::Null) {  // empty: an empty map
    doc->root = doc->add(YamlItem::Kind::Map);
  }
  const uint32_t root = doc->root;
  return InputNode(std::move(doc), root, "");
}

namespace {

/// The value of a `--set KEY=VALUE`, parsed apart (its marks are in VALUE) and copied into `doc`.
uint32_t settingValue(YamlDocument& doc, const std::string& option, const std::string& key, const std::string& value) {
  try {
    YamlDocument scratch;
    scratch.file = doc.file;
    const uint32_t r = parseInto(scratch, value, key);
    return r == kNone ? doc.add(YamlItem::Kind::Null) : importTree(doc, scratch, r);
  } catch (const YAML::Exception& e) {
    throw InputError(option + " " + key + ": expected a YAML value, got '" + truncateEcho(value) + "' (" + e.msg + ")");
  }
}

/// A copy of map item `map` with `child` as the value of `key` (replaced, or appended with a new
/// key): copy on write, so that a map an alias shares elsewhere keeps its value there.
uint32_t withChild(YamlDocument& doc, uint32_t map, std::string_view key, uint32_t child) {
  YamlItem copy = doc.items[map];
  const uint32_t p = doc.pairOf(map, key);
  const uint32_t first = static_cast<uint32_t>(doc.children.size());
  for (uint32_t c = 0; c < copy.childCount(); ++c) {
    const uint32_t kid = doc.children[copy.first + c];  // (a range of the vector itself may not be inserted)
    doc.children.push_back(kid);
  }
  if (p < copy.count) {
    doc.children[first + 2 * p + 1] = child;
  } else {
    const uint32_t k = doc.addScalar(key);
    doc.children.push_back(k);
    doc.children.push_back(child);
    ++copy.count;
  }
  copy.first = first;
  doc.items.push_back(copy);
  return static_cast<uint32_t>(doc.items.size() - 1);
}

}  // namespace

InputNode InputNode::withSettings(const std::vector<std::pair<std::string, std::string>>& key_values,
                                  const std::string& name, const std::string& option) const {
  auto doc = std::make_shared<YamlDocument>(*doc_);
  doc->file = name;
  uint32_t root = item_;
  for (const auto& [key, value] : key_values) {
    uint32_t v = settingValue(*doc, option, key, value);
    std::vector<std::string> parts;
    for (size_t b = 0;;) {
      const size_t d = key.find('.', b);
      parts.push_back(key.substr(b, d == std::string::npos ? std::string::npos : d - b));
      if (parts.back().empty())
        throw InputError(option + " " + key + ": expected dot-separated non-empty keys (e.g. waves.amplitude)");
      if (d == std::string::npos) break;
      b = d + 1;
    }
    // the maps along the path, root first (created where a key is absent or empty)
    if (doc->items[root].kind != YamlItem::Kind::Map)
      throw InputError(option + " " + key + ": expected a key inside a map, got the top level (not a map)");
    std::vector<uint32_t> chain{root};
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
      uint32_t next = doc->valueOf(chain.back(), parts[i]);
      if (next == kNone || doc->items[next].kind == YamlItem::Kind::Null) next = doc->add(YamlItem::Kind::Map);
      if (doc->items[next].kind != YamlItem::Kind::Map)
        throw InputError(option + " " + key + ": expected a key inside a map, got '" + parts[i] + "' (not a map)");
      chain.push_back(next);
    }
    for (size_t i = chain.size(); i-- > 0;) v = withChild(*doc, chain[i], parts[i], v);
    root = v;
  }
  doc->root = root;
  return InputNode(std::move(doc), root, "");
}

std::string InputNode::toYaml() const {
  const YamlDocument& d = *doc_;
  // the uses of every item reachable from this node (a shared item's subtree counted once)
  std::unordered_map<uint32_t, uint32_t> uses;
  std::vector<uint32_t> todo{item_};
  while (!todo.empty()) {
    const uint32_t i = todo.back();
    todo.pop_back();
    if (uses[i]++ > 0) continue;
    const YamlItem& it = d.items[i];
    for (uint32_t k = 0; k < it.childCount(); ++k) todo.push_back(d.children[it.first + k]);
  }
  std::unordered_map<uint32_t, std::string> anchors;  // shared items written so far
  YAML::Emitter em;
  // depth-first in document order: an anchor is always written before its aliases
  auto emit = [&](auto& self, uint32_t i) -> void {
    if (uses[i] > 1) {
      if (const auto a = anchors.find(i); a != anchors.end()) {
        em << YAML::Alias(a->second);
        return;
      }
      const std::string name = "a" + std::to_string(anchors.size() + 1);
      anchors.emplace(i, name);
      em << YAML::Anchor(name);
    }
    const YamlItem& it = d.items[i];
    const uint32_t first = it.first, n = it.childCount();
    switch (it.kind) {
      case YamlItem::Kind::Null: em << YAML::Null; break;
      case YamlItem::Kind::Scalar: em << std::string(d.scalar(it)); break;  // quoted where plain would read otherwise
      case YamlItem::Kind::Sequence:
        em << YAML::BeginSeq;
        for (uint32_t k = 0; k < n; ++k) self(self, d.children[first + k]);
        em << YAML::EndSeq;
        break;
      case YamlItem::Kind::Map:
        em << YAML::BeginMap;
        for (uint32_t k = 0; k < n; k += 2) {
          em << YAML::Key;
          self(self, d.children[first + k]);
          em << YAML::Value;
          self(self, d.children[first + k + 1]);
        }
        em << YAML::EndMap;
        break;
    }
  };
  emit(emit, item_);
  if (!em.good()) throw std::logic_error("InputNode::toYaml: " + em.GetLastError());
  return std::string(em.c_str()) + "\n";
}

bool InputNode::isMap() const { return doc_->items[item_].kind == YamlItem::Kind::Map; }
bool InputNode::isSequence() const { return doc_->items[item_].kind == YamlItem::Kind::Sequence; }
bool InputNode::isScalar() const { return doc_->items[item_].kind == YamlItem::Kind::Scalar; }
size_t InputNode::size() const {
  const YamlItem& it = doc_->items[item_];
  return it.kind == YamlItem::Kind::Map || it.kind == YamlItem::Kind::Sequence ? it.count : 0;
}

std::string InputNode::keyOf(uint32_t key) const {
  const YamlItem& k = doc_->items[key];
  if (k.kind != YamlItem::Kind::Scalar)
    throw InputError(prefix(*doc_, key) + shown(path_) + ": expected a plain key name, got a " +
                     (k.kind == YamlItem::Kind::Map ? "map" : k.kind == YamlItem::Kind::Sequence ? "list" : "null") +
                     " as key");
  return std::string(doc_->scalar(k));
}

std::string InputNode::childPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

uint32_t InputNode::find(const std::string& key) const { return doc_->valueOf(item_, key); }

std::string InputNode::where() const { return prefix(*doc_, item_) + shown(path_) + ": "; }

std::string InputNode::describe() const {
  const YamlItem& it = doc_->items[item_];
  switch (it.kind) {
    case YamlItem::Kind::Null: return "an empty value";
    case YamlItem::Kind::Scalar: return "'" + truncateEcho(std::string(doc_->scalar(it))) + "'";
    case YamlItem::Kind::Sequence: return "a list of " + std::to_string(it.count);
    case YamlItem::Kind::Map: return "a map";
  }
  return "?";
}

void InputNode::fail(const std::string& expected) const {
  throw InputError(where() + "expected " + expected + ", got " + describe());
}
void InputNode::failMessage(const std::string& message) const { throw InputError(where() + message); }

bool InputNode::has(const std::string& key) const { return find(key) != kNone; }

InputNode InputNode::operator[](const std::string& key) const {
  if (!isMap()) fail("a map with key '" + key + "'");
  const uint32_t child = find(key);
  if (child == kNone) throw InputError(where() + "missing required key '" + key + "'");
  return InputNode(doc_, child, childPath(key));
}

std::optional<InputNode> InputNode::optional(const std::string& key) const {
  const uint32_t child = find(key);
  if (child == kNone) return std::nullopt;
  return InputNode(doc_, child, childPath(key));
}

std::vector<InputNode> InputNode::elements() const {
  if (!isSequence()) fail("a list");
  const YamlItem& it = doc_->items[item_];
  std::vector<InputNode> out;
  out.reserve(it.count);
  for (uint32_t i = 0; i < it.count; ++i)
    out.push_back(InputNode(doc_, doc_->children[it.first + i], path_ + "[" + std::to_string(i) + "]"));
  return out;
}

std::vector<std::string> InputNode::keys() const {
  if (!isMap()) fail("a map");
  const YamlItem& it = doc_->items[item_];
  std::vector<std::string> k;
  for (uint32_t p = 0; p < it.count; ++p) k.push_back(keyOf(doc_->children[it.first + 2 * p]));
  return k;
}

void InputNode::checkKeys(std::initializer_list<const char*> allowed) const {
  if (!isMap()) fail("a map");
  const YamlItem& it = doc_->items[item_];
  for (uint32_t p = 0; p < it.count; ++p) {
    const uint32_t key_item = doc_->children[it.first + 2 * p];
    const std::string key = keyOf(key_item);
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) throw InputError(prefix(*doc_, key_item) + childPath(key) + ": unknown key (expected one of: " + join(allowed) + ")");
  }
}

double InputNode::asDouble() const {
  if (!isScalar()) fail("a number");
  double x = 0.0;
  if (!decodeNumber(doc_->scalar(item_), x) || !std::isfinite(x)) fail("a finite number");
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
  if (!isScalar()) fail("an integer");
  long x = 0;
  if (!decodeNumber(doc_->scalar(item_), x)) {
    // a number with an integer value is an integer whatever its notation (max_steps: 1e9, 2.0)
    double d = 0.0;
    if (!decodeNumber(doc_->scalar(item_), d) || !std::isfinite(d) || d != std::trunc(d) || std::fabs(d) >= 0x1p63)
      fail("an integer");
    x = static_cast<long>(d);
  }
  if (x < lo || x > hi) fail("an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

bool InputNode::asBool() const {
  bool b = false;
  if (!isScalar() || !YAML::convert<bool>::decode(YAML::Node(asString()), b)) fail("true or false");
  return b;
}

std::string InputNode::asString() const {
  if (!isScalar()) fail("a string");
  return std::string(doc_->scalar(item_));
}

std::string InputNode::asChoice(std::initializer_list<const char*> choices) const {
  if (isScalar()) {
    const std::string_view s = doc_->scalar(item_);
    for (const char* c : choices)
      if (s == c) return std::string(s);
  }
  fail("one of " + join(choices));
}

Eigen::Vector3d InputNode::asVec3() const {
  if (!isSequence() || size() != 3) fail("a list of 3 numbers");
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
