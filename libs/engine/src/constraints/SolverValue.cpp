#include "knowteam/engine/constraints/SolverValue.hpp"

#include <bit>
#include <cstring>
#include <sstream>

namespace knowteam::engine {
namespace {

constexpr std::uint8_t kReal = 1;
constexpr std::uint8_t kInteger = 2;
constexpr std::uint8_t kSymbol = 3;

void putWord(std::vector<std::uint8_t>& out, std::uint64_t word) {
  for (int i = 0; i < 8; ++i) {
    out.push_back(static_cast<std::uint8_t>(word >> (8 * i)));
  }
}

std::uint64_t getWord(std::span<const std::uint8_t> bytes) {
  std::uint64_t word = 0;
  for (int i = 0; i < 8; ++i) {
    word |= static_cast<std::uint64_t>(bytes[static_cast<std::size_t>(i)]) << (8 * i);
  }
  return word;
}

}  // namespace

std::optional<double> SolverValue::number() const {
  if (const auto* d = std::get_if<double>(&value_)) {
    return *d;
  }
  if (const auto* i = std::get_if<std::int64_t>(&value_)) {
    return static_cast<double>(*i);
  }
  return std::nullopt;
}

std::optional<std::int64_t> SolverValue::asInteger() const {
  if (const auto* i = std::get_if<std::int64_t>(&value_)) {
    return *i;
  }
  return std::nullopt;
}

std::optional<std::string> SolverValue::asSymbol() const {
  if (const auto* s = std::get_if<std::string>(&value_)) {
    return *s;
  }
  return std::nullopt;
}

std::string SolverValue::toString() const {
  if (const auto* s = std::get_if<std::string>(&value_)) {
    return *s;
  }
  if (const auto* i = std::get_if<std::int64_t>(&value_)) {
    return std::to_string(*i);
  }
  std::ostringstream out;
  out.precision(17);
  out << std::get<double>(value_);
  return out.str();
}

std::vector<std::uint8_t> SolverValue::encode() const {
  std::vector<std::uint8_t> out;
  if (const auto* d = std::get_if<double>(&value_)) {
    out.push_back(kReal);
    putWord(out, std::bit_cast<std::uint64_t>(*d));
  } else if (const auto* i = std::get_if<std::int64_t>(&value_)) {
    out.push_back(kInteger);
    putWord(out, static_cast<std::uint64_t>(*i));
  } else {
    const auto& s = std::get<std::string>(value_);
    out.resize(1 + s.size());
    out[0] = kSymbol;
    if (!s.empty()) {
      std::memcpy(out.data() + 1, s.data(), s.size());
    }
  }
  return out;
}

std::optional<SolverValue> SolverValue::decode(std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) {
    return std::nullopt;
  }
  const auto rest = bytes.subspan(1);
  switch (bytes[0]) {
    case kReal:
      if (rest.size() != 8) {
        return std::nullopt;
      }
      return real(std::bit_cast<double>(getWord(rest)));
    case kInteger:
      if (rest.size() != 8) {
        return std::nullopt;
      }
      return integer(static_cast<std::int64_t>(getWord(rest)));
    case kSymbol:
      return symbol(std::string(rest.begin(), rest.end()));
    default:
      return std::nullopt;
  }
}

}  // namespace knowteam::engine
