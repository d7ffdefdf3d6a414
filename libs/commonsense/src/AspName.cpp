#include "knowteam/commonsense/AspName.hpp"

#include "knowteam/commonsense/ConceptUri.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {

namespace {

constexpr std::string_view kPrefix = "nZ";
constexpr char kHex[] = "0123456789ABCDEF";

bool plain(char c) {
  return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}

int hexValue(char c) {
  if (c >= '0' && c <= '9') {
    return c - '0';
  }
  if (c >= 'A' && c <= 'F') {
    return c - 'A' + 10;
  }
  return -1;
}

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (plain(c)) {
      out += c;
    } else {
      const auto byte = static_cast<unsigned char>(c);
      out += 'X';
      out += kHex[byte >> 4];
      out += kHex[byte & 0xF];
    }
  }
  return out;
}

}  // namespace

std::string toAspConstant(std::string_view text) {
  if (text.empty()) {
    throw InputError("an empty concept has no ASP name");
  }
  std::string out = escape(text);
  if (!(out[0] >= 'a' && out[0] <= 'z') || out == "not") {
    out.insert(0, kPrefix);
  }
  return out;
}

std::string fromAspConstant(std::string_view constant) {
  const std::string original(constant);
  auto fail = [&](const char* why) -> std::string {
    throw InputError(std::string("'") + original + "' is not an encoded concept: " + why);
  };
  if (constant.starts_with(kPrefix)) {
    constant.remove_prefix(kPrefix.size());
  }
  if (constant.empty()) {
    return fail("nothing after the prefix");
  }
  std::string out;
  for (std::size_t i = 0; i < constant.size(); ++i) {
    const char c = constant[i];
    if (plain(c)) {
      out += c;
      continue;
    }
    if (c != 'X' || i + 2 >= constant.size()) {
      return fail("unexpected character");
    }
    const int hi = hexValue(constant[i + 1]);
    const int lo = hexValue(constant[i + 2]);
    if (hi < 0 || lo < 0) {
      return fail("bad escape");
    }
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return out;
}

namespace {

// Relation names are ConceptNet's CamelCase words ("AtLocation", "dbpedia/genus"): letters,
// digits and '_' stay, '/' becomes '_', anything else is written as X and two hex digits.
std::string predicateBody(std::string_view relationUriText) {
  std::string out;
  for (const char c : relationName(relationUriText)) {
    if ((c >= 'A' && c <= 'Z') || plain(c)) {
      out += c;
    } else if (c == '/') {
      out += '_';
    } else {
      const auto byte = static_cast<unsigned char>(c);
      out += 'X';
      out += kHex[byte >> 4];
      out += kHex[byte & 0xF];
    }
  }
  return out;
}

}  // namespace

std::string commonsensePredicate(std::string_view relationUriText) {
  return "cs_" + predicateBody(relationUriText);
}

std::string situationalPredicate(std::string_view relationUriText) {
  std::string name = predicateBody(relationUriText);
  if (!name.empty() && name[0] >= 'A' && name[0] <= 'Z') {
    name[0] = static_cast<char>(name[0] - 'A' + 'a');
  }
  if (name.empty() || !(name[0] >= 'a' && name[0] <= 'z') || name == "not") {
    name.insert(0, "r_");
  }
  return name;
}

}  // namespace knowteam::commonsense
