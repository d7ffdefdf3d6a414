#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "knowteam/core/Error.hpp"
#include "knowteam/core/Time.hpp"

namespace YAML {
class Node;
}

namespace knowteam {

// One node of a configuration file (YAML 1.2; JSON is YAML too), with where it stands: every
// error it raises is an InputError naming the file, the line and column, and the key path
// ("plans.master", "worldModel.buffers[2].capacity"). A value type: copies share the document.
class ConfigNode {
 public:
  // Throws InputError with the file, line and column of a syntax error, or when the file cannot
  // be read. An empty file is an empty map.
  static ConfigNode loadFile(const std::filesystem::path& file);
  // `origin` names the text in errors (a file name); relative paths resolve against `base`.
  static ConfigNode parse(std::string_view text, std::string origin,
                          std::filesystem::path base = {});

  ConfigNode(const ConfigNode&);
  ConfigNode& operator=(const ConfigNode&);
  ConfigNode(ConfigNode&&) noexcept;
  ConfigNode& operator=(ConfigNode&&) noexcept;
  ~ConfigNode();

  bool isMap() const;
  bool isList() const;
  bool isScalar() const;
  bool isNull() const;

  // Map access. has(): the key is present (with any value, null too).
  bool has(std::string_view key) const;
  // The value under a required key; InputError "missing key 'k'" at this map otherwise.
  ConfigNode operator[](std::string_view key) const;
  // The value under an optional key; nullopt when absent or null.
  std::optional<ConfigNode> find(std::string_view key) const;
  // Throws InputError at the first key of this map that is not in `known`, naming the nearest
  // known key when one is close ("unknown key 'teacher' (did you mean 'teachers'?)"); also when
  // this node is not a map ("must be a map").
  void allowOnly(std::initializer_list<std::string_view> known) const;
  void allowOnly(const std::vector<std::string>& known) const;
  // Map entries in file order.
  std::vector<std::pair<std::string, ConfigNode>> entries() const;
  // List elements; a map or scalar is an error ("must be a list").
  std::vector<ConfigNode> items() const;

  // Scalars, each with a clear error naming the key when the value has another type or range.
  std::string asString() const;
  bool asBool() const;
  double asNumber() const;                           // finite
  double asNumber(double least, double most) const;  // finite, within [least, most]
  std::int64_t asInteger(std::int64_t least, std::int64_t most) const;
  std::uint64_t asCount(std::uint64_t least = 0) const;  // a whole number >= least
  Duration asSeconds(double least = 0) const;            // a number of seconds >= least
  // A path; relative ones resolve against the configuration file's folder.
  std::filesystem::path asPath() const;
  // A string, or a list of strings.
  std::vector<std::string> asStrings() const;
  std::vector<std::filesystem::path> asPaths() const;
  // A map of scalars to their text.
  std::map<std::string, std::string> asStringMap() const;
  // The node as JSON (numbers, booleans and null by YAML's core schema; other scalars strings).
  nlohmann::json asJson() const;

  // Optional helpers: the key's value, else `fallback`.
  std::string stringOr(std::string_view key, std::string fallback) const;
  double numberOr(std::string_view key, double fallback, double least, double most) const;
  std::uint64_t countOr(std::string_view key, std::uint64_t fallback,
                        std::uint64_t least = 0) const;
  bool boolOr(std::string_view key, bool fallback) const;

  // "file:line:column [key.path]".
  Location location() const;
  const std::string& keyPath() const;
  const std::string& file() const;
  const std::filesystem::path& base() const;
  // An InputError located at this node: "<file>:<line>:<column> [<key path>]: <message>".
  InputError error(const std::string& message) const;

 private:
  struct Document;
  ConfigNode(std::shared_ptr<const Document> document, std::unique_ptr<YAML::Node> node,
             std::string keyPath);
  // A node below this one; `key` is its key in a map (an empty value is located at its key).
  ConfigNode child(const YAML::Node& node, std::string keyPath, const YAML::Node* key) const;
  // "must be a map" unless this is a map or empty.
  void requireMap() const;

  std::shared_ptr<const Document> document_;
  std::unique_ptr<YAML::Node> node_;
  std::string keyPath_;
  std::size_t line_ = 0;    // 1-based; 0: unknown
  std::size_t column_ = 0;  // 1-based
};

// Edit distance between two keys (for "did you mean"); exposed for tests.
std::size_t editDistance(std::string_view a, std::string_view b);
// The known word nearest to `word`, when it is close enough to suggest: an edit distance of at
// most max(2, length / 3), or `word` abbreviating it (it shares a prefix of 4 letters or more
// and two thirds of its length with the longer known word); nullopt otherwise.
std::optional<std::string> nearestWord(std::string_view word,
                                       const std::vector<std::string>& known);

}  // namespace knowteam
