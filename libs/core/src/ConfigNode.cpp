#include "knowteam/core/ConfigNode.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <system_error>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

namespace knowteam {

namespace {

// Aliases can make a document refer to itself (`a: &x [*x]`), and a few aliases can expand
// into an enormous tree: every walk is bounded in depth and in the nodes it visits.
constexpr int kMaxDepth = 128;
constexpr std::size_t kMaxNodes = 1'000'000;

constexpr std::string_view kStrTag = "tag:yaml.org,2002:str";

// Quoted and block scalars (tag "!") and explicit !!str are strings; plain ones resolve by the
// YAML core schema.
bool isQuoted(const YAML::Node& node) {
  return node.Tag() == "!" || node.Tag() == kStrTag;
}

std::string keyText(const YAML::Node& key) {
  return key.IsScalar() ? key.Scalar() : std::string();
}

std::string childPath(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string itemPath(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

std::pair<std::size_t, std::size_t> lineColumn(const YAML::Mark& mark) {
  if (mark.is_null() || mark.line < 0 || mark.column < 0) {
    return {0, 0};
  }
  return {static_cast<std::size_t>(mark.line) + 1, static_cast<std::size_t>(mark.column) + 1};
}

// A number as text for messages: 1000, 0.5, 1e+100.
std::string show(double v) {
  return fmt::format("{}", v);
}

// What a plain scalar is by the YAML 1.2 core schema.
enum class Plain { String, Integer, Float, Infinity, NaN, Bool };

bool allOf(std::string_view s, bool (*pred)(char)) {
  return !s.empty() && std::all_of(s.begin(), s.end(), pred);
}
bool isDigit(char c) {
  return c >= '0' && c <= '9';
}
bool isOctal(char c) {
  return c >= '0' && c <= '7';
}
bool isHex(char c) {
  return isDigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}

bool isCoreInteger(std::string_view s) {
  if (s.size() > 2 && s[0] == '0' && s[1] == 'o') {
    return allOf(s.substr(2), isOctal);
  }
  if (s.size() > 2 && s[0] == '0' && s[1] == 'x') {
    return allOf(s.substr(2), isHex);
  }
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    s.remove_prefix(1);
  }
  return allOf(s, isDigit);
}

// [-+]? ( \. [0-9]+ | [0-9]+ ( \. [0-9]* )? ) ( [eE] [-+]? [0-9]+ )?
bool isCoreFloat(std::string_view s) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t from = i;
    while (i < s.size() && isDigit(s[i])) {
      ++i;
    }
    return i - from;
  };
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) {
    ++i;
  }
  if (i < s.size() && s[i] == '.') {
    ++i;
    if (digits() == 0) {
      return false;
    }
  } else {
    if (digits() == 0) {
      return false;
    }
    if (i < s.size() && s[i] == '.') {
      ++i;
      digits();
    }
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) {
      ++i;
    }
    if (digits() == 0) {
      return false;
    }
  }
  return i == s.size();
}

Plain classify(std::string_view s) {
  if (isCoreInteger(s)) {
    return Plain::Integer;
  }
  if (isCoreFloat(s)) {
    return Plain::Float;
  }
  for (std::string_view inf : {".inf", ".Inf", ".INF"}) {
    if (s == inf ||
        (s.size() == inf.size() + 1 && (s[0] == '+' || s[0] == '-') && s.substr(1) == inf)) {
      return Plain::Infinity;
    }
  }
  if (s == ".nan" || s == ".NaN" || s == ".NAN") {
    return Plain::NaN;
  }
  if (s == "true" || s == "True" || s == "TRUE" || s == "false" || s == "False" || s == "FALSE") {
    return Plain::Bool;
  }
  return Plain::String;
}

// An integer in core-schema syntax, exactly; nullopt when it does not fit.
struct Whole {
  bool negative = false;
  std::uint64_t magnitude = 0;
};
std::optional<Whole> parseWhole(std::string_view s) {
  Whole w;
  int radix = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'o' || s[1] == 'x')) {
    radix = s[1] == 'o' ? 8 : 16;
    s.remove_prefix(2);
  } else if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    w.negative = s[0] == '-';
    s.remove_prefix(1);
  }
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), w.magnitude, radix);
  if (ec != std::errc() || end != s.data() + s.size()) {
    return std::nullopt;
  }
  if (w.magnitude == 0) {
    w.negative = false;
  }
  return w;
}

double parseDouble(std::string_view s) {
  if (!s.empty() && s[0] == '+') {
    s.remove_prefix(1);
  }
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range) {
    return s[0] == '-' ? -std::numeric_limits<double>::infinity()
                       : std::numeric_limits<double>::infinity();
  }
  (void)end;
  return v;
}

// The YAML 1.1 booleans people write in configuration files, and the core schema's.
std::optional<bool> parseBool(std::string_view s) {
  for (std::string_view t : {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"}) {
    if (s == t) {
      return true;
    }
  }
  for (std::string_view f : {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"}) {
    if (s == f) {
      return false;
    }
  }
  return std::nullopt;
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Null:
      return "empty";
    default:
      return "'" + node.Scalar() + "'";
  }
}

}  // namespace

struct ConfigNode::Document {
  std::string origin;
  std::filesystem::path base;
  YAML::Node root;
};

namespace {

// Checks the whole document once, when it is loaded: keys are scalars and unique in their map;
// the tree is not too deep (aliases may form cycles) nor too large (aliases may multiply it).
class Checker {
 public:
  explicit Checker(const std::string& origin) : origin_(origin) {}

  void check(const YAML::Node& node, const std::string& path, int depth) {
    if (++visited_ > kMaxNodes) {
      fail(node, path,
           "the document is too large (aliases expand to over " + std::to_string(kMaxNodes) +
               " nodes)");
    }
    if (depth > kMaxDepth) {
      fail(node, path,
           "nested too deeply (over " + std::to_string(kMaxDepth) +
               " levels; an alias that refers to itself?)");
    }
    if (node.IsMap()) {
      std::vector<std::string> seen;
      for (auto it = node.begin(); it != node.end(); ++it) {
        const YAML::Node key = it->first;
        if (!key.IsScalar() && !key.IsNull()) {
          fail(key, path, "a key must be a string, not " + describe(key));
        }
        const std::string text = keyText(key);
        const std::string keyPath = childPath(path, text);
        if (std::find(seen.begin(), seen.end(), text) != seen.end()) {
          fail(key, keyPath, "duplicate key '" + text + "'");
        }
        seen.push_back(text);
        check(it->second, keyPath, depth + 1);
      }
    } else if (node.IsSequence()) {
      std::size_t index = 0;
      for (auto it = node.begin(); it != node.end(); ++it, ++index) {
        check(*it, itemPath(path, index), depth + 1);
      }
    }
  }

 private:
  [[noreturn]] void fail(const YAML::Node& node, const std::string& path,
                         const std::string& message) const {
    const auto [line, column] = lineColumn(node.Mark());
    throw InputError(message, Location(origin_, line, column, path));
  }

  const std::string& origin_;
  std::size_t visited_ = 0;
};

}  // namespace

namespace {

// Walks the documents of a text without building them, for what YAML::Load does not say: a second
// document, and text yaml-cpp makes no progress on (a stray ',' at the top: it would report an
// endless stream of empty documents).
class DocumentCounter : public YAML::EventHandler {
 public:
  struct Document {
    bool content = false;
    YAML::Mark mark = YAML::Mark::null_mark();
  };
  std::vector<Document> documents;

  void OnDocumentStart(const YAML::Mark&) override { documents.emplace_back(); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { note(mark, false); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { note(mark, true); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    note(mark, true);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    note(mark, true);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    note(mark, true);
  }
  void OnMapEnd() override {}

 private:
  void note(const YAML::Mark& mark, bool content) {
    if (documents.empty()) {
      documents.emplace_back();
    }
    auto& d = documents.back();
    if (d.mark.is_null()) {
      d.mark = mark;
    }
    d.content = d.content || content;
  }
};

void checkDocuments(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentCounter counter;
  for (int i = 0; i < 3 && parser.HandleNextDocument(counter); ++i) {
  }
  const auto& docs = counter.documents;
  for (std::size_t i = 1; i < docs.size(); ++i) {
    const auto [line, column] = lineColumn(docs[i].mark);
    if (!docs[i].content && !docs[i - 1].content && docs[i].mark.pos == docs[i - 1].mark.pos) {
      throw InputError("cannot parse: unexpected text", Location(origin, line, column));
    }
    if (docs[i].content) {
      throw InputError("more than one YAML document (a second one starts here)",
                       Location(origin, line, column));
    }
  }
}

}  // namespace

ConfigNode ConfigNode::loadFile(const std::filesystem::path& file) {
  const std::string origin = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError("cannot read the configuration: is a directory", Location(origin));
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw InputError(std::string("cannot open the configuration: ") +
                         (err != 0 ? std::strerror(err) : "unknown error"),
                     Location(origin));
  }
  std::string text(std::istreambuf_iterator<char>(in), {});
  if (in.bad()) {
    throw InputError("cannot read the configuration", Location(origin));
  }
  auto base = std::filesystem::absolute(file, ec).parent_path();
  if (ec) {
    base = file.parent_path();
  }
  return parse(text, origin, base.lexically_normal());
}

ConfigNode ConfigNode::parse(std::string_view text, std::string origin,
                             std::filesystem::path base) {
  auto document = std::make_shared<Document>();
  document->origin = std::move(origin);
  document->base = std::move(base);
  try {
    const std::string copy(text);
    checkDocuments(copy, document->origin);
    YAML::Node root = YAML::Load(copy);
    if (root.IsNull()) {
      root = YAML::Node(YAML::NodeType::Map);  // an empty file is an empty map
    }
    document->root = root;
  } catch (const YAML::Exception& e) {
    const auto [line, column] = lineColumn(e.mark);
    throw InputError(e.msg.empty() ? "cannot parse" : e.msg,
                     Location(document->origin, line, column));
  }
  Checker(document->origin).check(document->root, "", 0);
  auto root = std::make_unique<YAML::Node>(document->root);
  return ConfigNode(std::move(document), std::move(root), "");
}

ConfigNode::ConfigNode(std::shared_ptr<const Document> document, std::unique_ptr<YAML::Node> node,
                       std::string keyPath)
    : document_(std::move(document)), node_(std::move(node)), keyPath_(std::move(keyPath)) {
  std::tie(line_, column_) = lineColumn(node_->Mark());
}

ConfigNode ConfigNode::child(const YAML::Node& node, std::string keyPath,
                             const YAML::Node* key) const {
  ConfigNode out(document_, std::make_unique<YAML::Node>(node), std::move(keyPath));
  // An empty value (`key:`) is marked where the next token starts: point at its key instead.
  if (key != nullptr && (node.IsNull() || out.line_ == 0)) {
    std::tie(out.line_, out.column_) = lineColumn(key->Mark());
  }
  return out;
}

ConfigNode::ConfigNode(const ConfigNode& other)
    : document_(other.document_),
      node_(std::make_unique<YAML::Node>(*other.node_)),
      keyPath_(other.keyPath_),
      line_(other.line_),
      column_(other.column_) {}

ConfigNode& ConfigNode::operator=(const ConfigNode& other) {
  if (this != &other) {
    document_ = other.document_;
    node_ = std::make_unique<YAML::Node>(*other.node_);
    keyPath_ = other.keyPath_;
    line_ = other.line_;
    column_ = other.column_;
  }
  return *this;
}

ConfigNode::ConfigNode(ConfigNode&&) noexcept = default;
ConfigNode& ConfigNode::operator=(ConfigNode&&) noexcept = default;
ConfigNode::~ConfigNode() = default;

bool ConfigNode::isMap() const {
  return node_->IsMap();
}
bool ConfigNode::isList() const {
  return node_->IsSequence();
}
bool ConfigNode::isScalar() const {
  return node_->IsScalar();
}
bool ConfigNode::isNull() const {
  return node_->IsNull();
}

void ConfigNode::requireMap() const {
  if (!node_->IsMap() && !node_->IsNull()) {
    throw error("must be a map");
  }
}

bool ConfigNode::has(std::string_view key) const {
  requireMap();
  if (!node_->IsMap()) {
    return false;
  }
  for (auto it = node_->begin(); it != node_->end(); ++it) {
    if (keyText(it->first) == key) {
      return true;
    }
  }
  return false;
}

ConfigNode ConfigNode::operator[](std::string_view key) const {
  requireMap();
  if (node_->IsMap()) {
    for (auto it = node_->begin(); it != node_->end(); ++it) {
      if (keyText(it->first) == key) {
        const YAML::Node k = it->first;
        return child(it->second, childPath(keyPath_, key), &k);
      }
    }
  }
  throw error("missing key '" + std::string(key) + "'");
}

std::optional<ConfigNode> ConfigNode::find(std::string_view key) const {
  requireMap();
  if (node_->IsMap()) {
    for (auto it = node_->begin(); it != node_->end(); ++it) {
      if (keyText(it->first) == key) {
        if (it->second.IsNull()) {
          return std::nullopt;
        }
        const YAML::Node k = it->first;
        return child(it->second, childPath(keyPath_, key), &k);
      }
    }
  }
  return std::nullopt;
}

void ConfigNode::allowOnly(std::initializer_list<std::string_view> known) const {
  allowOnly(std::vector<std::string>(known.begin(), known.end()));
}

void ConfigNode::allowOnly(const std::vector<std::string>& known) const {
  requireMap();
  if (!node_->IsMap()) {
    return;  // empty
  }
  for (auto it = node_->begin(); it != node_->end(); ++it) {
    const std::string key = keyText(it->first);
    if (std::find(known.begin(), known.end(), key) != known.end()) {
      continue;
    }
    std::string message = "unknown key '" + key + "'";
    if (const auto nearest = nearestWord(key, known)) {
      message += " (did you mean '" + *nearest + "'?)";
    }
    const auto [line, column] = lineColumn(it->first.Mark());
    throw InputError(message, Location(document_->origin, line, column, childPath(keyPath_, key)));
  }
}

std::vector<std::pair<std::string, ConfigNode>> ConfigNode::entries() const {
  requireMap();
  std::vector<std::pair<std::string, ConfigNode>> out;
  if (node_->IsMap()) {
    for (auto it = node_->begin(); it != node_->end(); ++it) {
      const std::string key = keyText(it->first);
      const YAML::Node k = it->first;
      out.emplace_back(key, child(it->second, childPath(keyPath_, key), &k));
    }
  }
  return out;
}

std::vector<ConfigNode> ConfigNode::items() const {
  if (!node_->IsSequence() && !node_->IsNull()) {
    throw error("must be a list");
  }
  std::vector<ConfigNode> out;
  if (node_->IsSequence()) {
    std::size_t index = 0;
    for (auto it = node_->begin(); it != node_->end(); ++it, ++index) {
      out.push_back(child(*it, itemPath(keyPath_, index), nullptr));
    }
  }
  return out;
}

std::string ConfigNode::asString() const {
  if (!node_->IsScalar()) {
    throw error("must be a string");
  }
  return node_->Scalar();
}

bool ConfigNode::asBool() const {
  if (node_->IsScalar() && !isQuoted(*node_)) {
    if (const auto b = parseBool(node_->Scalar())) {
      return *b;
    }
  }
  throw error("must be true or false, not " + describe(*node_));
}

double ConfigNode::asNumber() const {
  if (!node_->IsScalar() || isQuoted(*node_)) {
    throw error("must be a number, not " +
                (node_->IsScalar() ? "the string " + describe(*node_) : describe(*node_)));
  }
  const std::string& s = node_->Scalar();
  switch (classify(s)) {
    case Plain::Integer: {
      if (s.size() > 2 && s[0] == '0' && (s[1] == 'o' || s[1] == 'x')) {
        const auto w = parseWhole(s);
        if (!w) {
          throw error("must be a finite number, not " + describe(*node_));
        }
        return static_cast<double>(w->magnitude);
      }
      return parseDouble(s);
    }
    case Plain::Float: {
      const double v = parseDouble(s);
      if (!std::isfinite(v)) {
        throw error("must be a finite number, not " + describe(*node_));
      }
      return v;
    }
    case Plain::Infinity:
    case Plain::NaN:
      throw error("must be a finite number, not " + describe(*node_));
    default:
      throw error("must be a number, not " + describe(*node_));
  }
}

double ConfigNode::asNumber(double least, double most) const {
  const double v = asNumber();
  if (v < least || v > most) {
    if (most == std::numeric_limits<double>::max() ||
        most == std::numeric_limits<double>::infinity()) {
      throw error("must be at least " + show(least) + ", not " + show(v));
    }
    if (least == std::numeric_limits<double>::lowest() ||
        least == -std::numeric_limits<double>::infinity()) {
      throw error("must be at most " + show(most) + ", not " + show(v));
    }
    throw error("must be between " + show(least) + " and " + show(most) + ", not " + show(v));
  }
  return v;
}

std::int64_t ConfigNode::asInteger(std::int64_t least, std::int64_t most) const {
  const double approx = asNumber();  // the type checks and messages of a number
  const std::string& s = node_->Scalar();
  std::int64_t v = 0;
  if (classify(s) == Plain::Integer) {
    const auto w = parseWhole(s);
    constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
    if (!w || (!w->negative && w->magnitude > kMax) || (w->negative && w->magnitude > kMax + 1)) {
      throw error("must be between " + std::to_string(least) + " and " + std::to_string(most) +
                  ", not " + s);
    }
    v = w->negative ? static_cast<std::int64_t>(0 - w->magnitude)
                    : static_cast<std::int64_t>(w->magnitude);
  } else {
    // 3.0 or 1e3: whole numbers written as floats.
    if (approx != std::floor(approx)) {
      throw error("must be a whole number, not " + s);
    }
    if (approx >= 9223372036854775808.0 || approx < -9223372036854775808.0) {
      throw error("must be between " + std::to_string(least) + " and " + std::to_string(most) +
                  ", not " + s);
    }
    v = static_cast<std::int64_t>(approx);
  }
  if (v < least || v > most) {
    if (most == std::numeric_limits<std::int64_t>::max()) {
      throw error("must be at least " + std::to_string(least) + ", not " + s);
    }
    throw error("must be between " + std::to_string(least) + " and " + std::to_string(most) +
                ", not " + s);
  }
  return v;
}

std::uint64_t ConfigNode::asCount(std::uint64_t least) const {
  constexpr auto kMax = std::numeric_limits<std::int64_t>::max();
  const double approx = asNumber();
  const std::string& s = node_->Scalar();
  if (approx < 0) {
    throw error("must not be negative, not " + s);
  }
  if (approx != std::floor(approx)) {
    throw error("must be a whole number, not " + s);
  }
  const std::int64_t v = [&] {
    try {
      return asInteger(0, kMax);
    } catch (const InputError&) {
      throw error("must be at most " + std::to_string(kMax) + ", not " + s);
    }
  }();
  const auto count = static_cast<std::uint64_t>(v);
  if (count < least) {
    throw error("must be at least " + std::to_string(least) + ", not " + s);
  }
  return count;
}

Duration ConfigNode::asSeconds(double least) const {
  // Nanoseconds in 64 bits last 292 years; a billion seconds (31 years) is plenty.
  constexpr double kMostSeconds = 1e9;
  const double s = asNumber();
  if (s < least) {
    throw error("must be at least " + show(least) + " seconds, not " + show(s));
  }
  if (s > kMostSeconds) {
    throw error("must be at most " + show(kMostSeconds) + " seconds, not " + show(s));
  }
  return fromSeconds(s);
}

std::filesystem::path ConfigNode::asPath() const {
  const std::string text = asString();
  if (text.empty()) {
    throw error("must be a path, not empty");
  }
  if (text.find('\0') != std::string::npos) {
    throw error("must be a path (it contains a NUL character)");
  }
  std::filesystem::path p(text);
  if (p.is_relative() && !document_->base.empty()) {
    p = document_->base / p;
  }
  return p.lexically_normal();
}

std::vector<std::string> ConfigNode::asStrings() const {
  if (node_->IsScalar()) {
    return {node_->Scalar()};
  }
  if (!node_->IsSequence() && !node_->IsNull()) {
    throw error("must be a string or a list of strings");
  }
  std::vector<std::string> out;
  for (const auto& item : items()) {
    out.push_back(item.asString());
  }
  return out;
}

std::vector<std::filesystem::path> ConfigNode::asPaths() const {
  if (node_->IsScalar()) {
    return {asPath()};
  }
  if (!node_->IsSequence() && !node_->IsNull()) {
    throw error("must be a path or a list of paths");
  }
  std::vector<std::filesystem::path> out;
  for (const auto& item : items()) {
    out.push_back(item.asPath());
  }
  return out;
}

std::map<std::string, std::string> ConfigNode::asStringMap() const {
  std::map<std::string, std::string> out;
  for (const auto& [key, value] : entries()) {
    out.emplace(key, value.asString());
  }
  return out;
}

namespace {

nlohmann::json toJson(const YAML::Node& node, int depth) {
  if (depth > kMaxDepth) {
    return nullptr;  // the document was checked when it was loaded; defensive only
  }
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      nlohmann::json out = nlohmann::json::object();
      for (auto it = node.begin(); it != node.end(); ++it) {
        out[keyText(it->first)] = toJson(it->second, depth + 1);
      }
      return out;
    }
    case YAML::NodeType::Sequence: {
      nlohmann::json out = nlohmann::json::array();
      for (auto it = node.begin(); it != node.end(); ++it) {
        out.push_back(toJson(*it, depth + 1));
      }
      return out;
    }
    case YAML::NodeType::Scalar: {
      const std::string& s = node.Scalar();
      if (isQuoted(node)) {
        return s;
      }
      switch (classify(s)) {
        case Plain::Bool:
          return s[0] == 't' || s[0] == 'T';
        case Plain::Integer: {
          const auto w = parseWhole(s);
          constexpr auto kMax =
              static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
          if (!w) {
            return parseDouble(s);  // too large for 64 bits
          }
          if (!w->negative) {
            if (w->magnitude <= kMax) {
              return static_cast<std::int64_t>(w->magnitude);
            }
            return w->magnitude;
          }
          if (w->magnitude <= kMax + 1) {
            return static_cast<std::int64_t>(0 - w->magnitude);
          }
          return parseDouble(s);
        }
        case Plain::Float: {
          const double v = parseDouble(s);
          return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(s);
        }
        default:
          return s;  // also .inf and .nan: JSON has no such numbers
      }
    }
    default:
      return nullptr;
  }
}

}  // namespace

nlohmann::json ConfigNode::asJson() const {
  return toJson(*node_, 0);
}

std::string ConfigNode::stringOr(std::string_view key, std::string fallback) const {
  const auto value = find(key);
  return value ? value->asString() : std::move(fallback);
}

double ConfigNode::numberOr(std::string_view key, double fallback, double least,
                            double most) const {
  const auto value = find(key);
  return value ? value->asNumber(least, most) : fallback;
}

std::uint64_t ConfigNode::countOr(std::string_view key, std::uint64_t fallback,
                                  std::uint64_t least) const {
  const auto value = find(key);
  return value ? value->asCount(least) : fallback;
}

bool ConfigNode::boolOr(std::string_view key, bool fallback) const {
  const auto value = find(key);
  return value ? value->asBool() : fallback;
}

Location ConfigNode::location() const {
  return Location(document_->origin, line_, column_, keyPath_);
}

const std::string& ConfigNode::keyPath() const {
  return keyPath_;
}

const std::string& ConfigNode::file() const {
  return document_->origin;
}

const std::filesystem::path& ConfigNode::base() const {
  return document_->base;
}

InputError ConfigNode::error(const std::string& message) const {
  return InputError(message, location());
}

std::optional<std::string> nearestWord(std::string_view word,
                                       const std::vector<std::string>& known) {
  const std::string* nearest = nullptr;
  std::size_t best = std::numeric_limits<std::size_t>::max();
  for (const auto& k : known) {
    std::size_t d = editDistance(word, k);
    // An abbreviation ("clingoArgs", "groundMillis"): most of the word begins the known one.
    std::size_t common = 0;
    while (common < word.size() && common < k.size() && word[common] == k[common]) {
      ++common;
    }
    if (common >= 4 && 3 * common >= 2 * word.size() && k.size() > word.size()) {
      d = std::min<std::size_t>(d, 1);
    }
    if (d < best) {
      best = d;
      nearest = &k;
    }
  }
  if (nearest == nullptr || best == 0 || best > std::max<std::size_t>(2, word.size() / 3)) {
    return std::nullopt;
  }
  return *nearest;
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  // Optimal string alignment: insertions, deletions, substitutions and swaps of neighbours.
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  std::vector<std::size_t> before(m + 1), previous(m + 1), current(m + 1);
  for (std::size_t j = 0; j <= m; ++j) {
    previous[j] = j;
  }
  for (std::size_t i = 1; i <= n; ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        current[j] = std::min(current[j], before[j - 2] + 1);
      }
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[m];
}

}  // namespace knowteam
