#pragma once

// Typed, error-collecting access to the fields of one JSON object of a plan file.
#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "knowteam/engine/io/Diagnostic.hpp"

namespace knowteam::engine::io::detail {

// Where the parser is: the file and the diagnostics it adds to.
struct ParseContext {
  std::string file;
  std::vector<Diagnostic>* diagnostics = nullptr;

  void error(std::optional<model::ElementId> element, std::string path, std::string reason) const;
  void warning(std::optional<model::ElementId> element, std::string path, std::string reason) const;
};

// Reads fields of one object. A field of the wrong type is an error; a missing field takes its
// default unless required; a field the format does not know is a warning (a typo must not pass
// silently as a default value).
class JsonFields {
 public:
  JsonFields(const nlohmann::json& object, std::string path, const ParseContext& context,
             std::initializer_list<std::string_view> known);

  bool valid() const { return valid_; }
  const std::string& path() const { return path_; }
  std::optional<model::ElementId> element() const { return element_; }
  std::string at(std::string_view key) const { return path_ + "/" + std::string(key); }

  // The element's "id" (required). Remembered for later messages about this object.
  std::optional<model::ElementId> id();
  std::string string(std::string_view key, std::string fallback = {});
  bool boolean(std::string_view key, bool fallback);
  long long integer(std::string_view key, long long fallback);
  double number(std::string_view key, double fallback);
  // Present and not null.
  const nlohmann::json* value(std::string_view key) const;
  // An array field; nullptr when missing or null (a wrong type is reported).
  const nlohmann::json* array(std::string_view key);
  // An object field; nullptr when missing or null (a wrong type is reported).
  const nlohmann::json* object(std::string_view key);
  void error(std::string_view key, std::string reason) const;

 private:
  const nlohmann::json* field(std::string_view key) const;
  void wrongType(std::string_view key, const char* expected) const;

  const nlohmann::json& object_;
  std::string path_;
  const ParseContext& context_;
  std::optional<model::ElementId> element_;
  bool valid_ = true;
};

// An id from a JSON number (either signedness); nullopt when it is not an integer in range.
std::optional<model::ElementId> toElementId(const nlohmann::json& value);

}  // namespace knowteam::engine::io::detail
