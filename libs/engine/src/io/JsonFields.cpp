#include "JsonFields.hpp"

#include <limits>

namespace knowteam::engine::io::detail {

void ParseContext::error(std::optional<model::ElementId> element, std::string path,
                         std::string reason) const {
  diagnostics->push_back(
      {Diagnostic::Severity::Error, file, element, std::move(path), std::move(reason), 0, 0});
}

void ParseContext::warning(std::optional<model::ElementId> element, std::string path,
                           std::string reason) const {
  diagnostics->push_back(
      {Diagnostic::Severity::Warning, file, element, std::move(path), std::move(reason), 0, 0});
}

std::optional<model::ElementId> toElementId(const nlohmann::json& value) {
  if (value.is_number_unsigned()) {
    const auto u = value.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<model::ElementId>::max())) {
      return std::nullopt;
    }
    return static_cast<model::ElementId>(u);
  }
  if (value.is_number_integer()) {
    return value.get<std::int64_t>();
  }
  return std::nullopt;
}

JsonFields::JsonFields(const nlohmann::json& object, std::string path, const ParseContext& context,
                       std::initializer_list<std::string_view> known)
    : object_(object), path_(std::move(path)), context_(context) {
  if (!object_.is_object()) {
    valid_ = false;
    context_.error(std::nullopt, path_.empty() ? "/" : path_,
                   std::string("expected an object, found ") + object_.type_name());
    return;
  }
  if (object_.contains("id")) {
    element_ = toElementId(object_["id"]);
  }
  for (const auto& [key, v] : object_.items()) {
    bool isKnown = false;
    for (auto k : known) {
      isKnown = isKnown || k == key;
    }
    if (!isKnown) {
      context_.warning(element_, at(key), "unknown field '" + key + "' ignored");
    }
  }
}

const nlohmann::json* JsonFields::field(std::string_view key) const {
  if (!valid_) {
    return nullptr;
  }
  const auto it = object_.find(key);
  if (it == object_.end() || it->is_null()) {
    return nullptr;
  }
  return &*it;
}

void JsonFields::wrongType(std::string_view key, const char* expected) const {
  const auto* f = field(key);
  context_.error(element_, at(key),
                 std::string("expected ") + expected + ", found " + (f ? f->type_name() : "null"));
}

void JsonFields::error(std::string_view key, std::string reason) const {
  context_.error(element_, key.empty() ? path_ : at(key), std::move(reason));
}

std::optional<model::ElementId> JsonFields::id() {
  const auto* f = field("id");
  if (f == nullptr) {
    if (valid_) {
      context_.error(std::nullopt, at("id"), "missing element id");
    }
    return std::nullopt;
  }
  element_ = toElementId(*f);
  if (!element_) {
    wrongType("id", "a 64-bit integer id");
  }
  return element_;
}

std::string JsonFields::string(std::string_view key, std::string fallback) {
  const auto* f = field(key);
  if (f == nullptr) {
    return fallback;
  }
  if (!f->is_string()) {
    wrongType(key, "a string");
    return fallback;
  }
  return f->get<std::string>();
}

bool JsonFields::boolean(std::string_view key, bool fallback) {
  const auto* f = field(key);
  if (f == nullptr) {
    return fallback;
  }
  if (!f->is_boolean()) {
    wrongType(key, "true or false");
    return fallback;
  }
  return f->get<bool>();
}

long long JsonFields::integer(std::string_view key, long long fallback) {
  const auto* f = field(key);
  if (f == nullptr) {
    return fallback;
  }
  if (f->is_number_unsigned()) {
    const auto u = f->get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<long long>::max())) {
      wrongType(key, "an integer in range");
      return fallback;
    }
    return static_cast<long long>(u);
  }
  if (!f->is_number_integer()) {
    wrongType(key, "an integer");
    return fallback;
  }
  return f->get<long long>();
}

double JsonFields::number(std::string_view key, double fallback) {
  const auto* f = field(key);
  if (f == nullptr) {
    return fallback;
  }
  if (!f->is_number()) {
    wrongType(key, "a number");
    return fallback;
  }
  return f->get<double>();
}

const nlohmann::json* JsonFields::value(std::string_view key) const {
  return field(key);
}

const nlohmann::json* JsonFields::array(std::string_view key) {
  const auto* f = field(key);
  if (f != nullptr && !f->is_array()) {
    wrongType(key, "an array");
    return nullptr;
  }
  return f;
}

const nlohmann::json* JsonFields::object(std::string_view key) {
  const auto* f = field(key);
  if (f != nullptr && !f->is_object()) {
    wrongType(key, "an object");
    return nullptr;
  }
  return f;
}

}  // namespace knowteam::engine::io::detail
