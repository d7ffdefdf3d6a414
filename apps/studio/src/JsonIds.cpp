#include "knowteam/studio/JsonIds.hpp"

#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

namespace knowteam::studio {

using nlohmann::json;

namespace {

constexpr std::int64_t kSafe = (std::int64_t{1} << 53);

bool isText(std::string_view key) {
  return key == "name" || key == "comment" || key == "text" || key == "conditionString";
}

void outward(json& v) {
  if (v.is_number_integer()) {
    if (v.is_number_unsigned()) {
      const auto u = v.get<std::uint64_t>();
      if (u > static_cast<std::uint64_t>(kSafe))
        v = std::to_string(u);
    } else {
      const auto i = v.get<std::int64_t>();
      if (i > kSafe || i < -kSafe)
        v = std::to_string(i);
    }
  } else if (v.is_array()) {
    for (auto& e : v)
      outward(e);
  } else if (v.is_object()) {
    for (auto& e : v)
      outward(e);
  }
}

void inward(json& v) {
  if (v.is_string()) {
    const auto& s = v.get_ref<const std::string&>();
    if (s.size() < 16 || s.size() > 20)
      return;
    const char* begin = s.data();
    const char* end = s.data() + s.size();
    std::int64_t i = 0;
    auto [p, ec] = std::from_chars(begin, end, i);
    if (ec == std::errc() && p == end) {
      if (i > kSafe || i < -kSafe)
        v = i;
      return;
    }
    std::uint64_t u = 0;
    auto [q, ec2] = std::from_chars(begin, end, u);
    if (ec2 == std::errc() && q == end)
      v = u;
  } else if (v.is_array()) {
    for (auto& e : v)
      inward(e);
  } else if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (!isText(it.key()))
        inward(it.value());
    }
  }
}

}  // namespace

json toBrowser(json value) {
  outward(value);
  return value;
}

json fromBrowser(json value) {
  inward(value);
  return value;
}

}  // namespace knowteam::studio
