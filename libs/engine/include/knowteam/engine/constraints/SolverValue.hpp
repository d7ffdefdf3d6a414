#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace knowteam::engine {

// A value a solver assigns to a variable: a real number (the CSP solver), an integer or a symbol
// (an ASP constant or string; the simple solver's domain values). A small value type.
class SolverValue {
 public:
  enum class Kind { Real, Integer, Symbol };

  static SolverValue real(double value) { return SolverValue(value); }
  static SolverValue integer(std::int64_t value) { return SolverValue(value); }
  static SolverValue symbol(std::string value) { return SolverValue(std::move(value)); }

  Kind kind() const { return static_cast<Kind>(value_.index()); }
  // Reals and integers as double; nullopt for a symbol.
  std::optional<double> number() const;
  // The integer; nullopt for anything else.
  std::optional<std::int64_t> asInteger() const;
  // The symbol's text; nullopt for a number.
  std::optional<std::string> asSymbol() const;
  // "2.5", "7", "cup1" (symbols as written).
  std::string toString() const;

  // The wire form inside a SolverResult: one kind byte, then 8 bytes little-endian or the text.
  std::vector<std::uint8_t> encode() const;
  // nullopt for bytes that are no encoded value.
  static std::optional<SolverValue> decode(std::span<const std::uint8_t> bytes);

  friend bool operator==(const SolverValue&, const SolverValue&) = default;

 private:
  explicit SolverValue(double v) : value_(v) {}
  explicit SolverValue(std::int64_t v) : value_(v) {}
  explicit SolverValue(std::string v) : value_(std::move(v)) {}
  std::variant<double, std::int64_t, std::string> value_;
};

}  // namespace knowteam::engine
