#pragma once

#include <array>
#include <compare>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

namespace knowteam {

// Identity of an agent (robot, software agent or human) in a team. Opaque 64-bit value: compared,
// hashed, printed and sent, never interpreted. Text form is the decimal value; ids can also be
// derived from a stable name ("leonardo") so that configuration files stay readable.
class AgentId {
 public:
  constexpr AgentId() = default;
  constexpr explicit AgentId(std::uint64_t value) : value_(value) {}

  // Stable across runs and machines (FNV-1a 64 of the name).
  static AgentId fromName(std::string_view name);
  // Parses the text form; nullopt for anything that is not a decimal 64-bit value.
  static std::optional<AgentId> parse(std::string_view text);
  // Little-endian wire form.
  static AgentId fromBytes(const std::array<std::uint8_t, 8>& bytes);

  constexpr std::uint64_t value() const { return value_; }
  constexpr bool valid() const { return value_ != 0; }
  std::string toString() const;
  std::array<std::uint8_t, 8> toBytes() const;

  friend constexpr auto operator<=>(AgentId, AgentId) = default;

 private:
  std::uint64_t value_ = 0;  // 0: no agent
};

std::ostream& operator<<(std::ostream& os, AgentId id);

}  // namespace knowteam

template <>
struct std::hash<knowteam::AgentId> {
  std::size_t operator()(knowteam::AgentId id) const noexcept {
    return std::hash<std::uint64_t>{}(id.value());
  }
};
