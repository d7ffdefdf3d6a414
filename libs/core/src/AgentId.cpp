#include "knowteam/core/AgentId.hpp"

#include <charconv>
#include <ostream>

namespace knowteam {

AgentId AgentId::fromName(std::string_view name) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (unsigned char c : name) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  return AgentId(hash == 0 ? 1 : hash);
}

std::optional<AgentId> AgentId::parse(std::string_view text) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc{} || ptr != end) {
    return std::nullopt;
  }
  return AgentId(value);
}

AgentId AgentId::fromBytes(const std::array<std::uint8_t, 8>& bytes) {
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    value |= static_cast<std::uint64_t>(bytes[i]) << (8 * i);
  }
  return AgentId(value);
}

std::string AgentId::toString() const {
  return std::to_string(value_);
}

std::array<std::uint8_t, 8> AgentId::toBytes() const {
  std::array<std::uint8_t, 8> bytes{};
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    bytes[i] = static_cast<std::uint8_t>(value_ >> (8 * i));
  }
  return bytes;
}

std::ostream& operator<<(std::ostream& os, AgentId id) {
  return os << id.value();
}

}  // namespace knowteam
