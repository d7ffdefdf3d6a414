#include "SimpleText.hpp"

#include <algorithm>
#include <charconv>
#include <regex>

#include "../text/PartVariables.hpp"
#include "../text/Statements.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::solvers::simple {

namespace {

std::optional<engine::SolverValue> parseValue(std::string_view item) {
  const char* first = item.data();
  const char* last = item.data() + item.size();
  std::int64_t integer = 0;
  if (auto [p, ec] = std::from_chars(first, last, integer); ec == std::errc{} && p == last) {
    return engine::SolverValue::integer(integer);
  }
  double real = 0.0;
  if (auto [p, ec] = std::from_chars(first, last, real); ec == std::errc{} && p == last) {
    return engine::SolverValue::real(real);
  }
  if (text::isIdentifier(item)) {
    return engine::SolverValue::symbol(std::string(item));
  }
  if (item.size() >= 2 && item.front() == '"' && item.back() == '"' &&
      item.substr(1, item.size() - 2).find('"') == std::string_view::npos) {
    return engine::SolverValue::symbol(std::string(item.substr(1, item.size() - 2)));
  }
  return std::nullopt;
}

}  // namespace

bool sameValue(const engine::SolverValue& a, const engine::SolverValue& b) {
  const auto x = a.number(), y = b.number();
  if (x && y) {
    return *x == *y;
  }
  return !x && !y && a.asSymbol() == b.asSymbol();
}

std::vector<DomainStatement> readSimpleText(const engine::ConstraintPart& part) {
  static const std::regex kStatement(R"(^\s*([A-Za-z_][A-Za-z0-9_]*)\s+in\s*\{([^{}]*)\}\s*$)");
  const std::string_view whole = text::constraintText(part);
  std::vector<DomainStatement> out;
  for (const auto& s : text::splitStatements(whole)) {
    const std::string statement(s.text);
    std::smatch m;
    if (!std::regex_match(statement, m, kStatement)) {
      const std::size_t start = s.text.find_first_not_of(" \t\r\n");
      throw InputError("expected 'name in {value, ...}'",
                       text::locate(whole, s.offset + start, part.origin));
    }
    DomainStatement d;
    d.variables = text::variablesNamed(part, m.str(1));
    if (d.variables.empty()) {
      throw InputError(
          "unknown variable '" + m.str(1) + "'",
          text::locate(whole, s.offset + static_cast<std::size_t>(m.position(1)), part.origin));
    }
    const std::size_t inner = s.offset + static_cast<std::size_t>(m.position(2));
    const std::string_view items = whole.substr(inner, static_cast<std::size_t>(m.length(2)));
    if (!text::trim(items).empty()) {
      std::size_t start = 0;
      while (start <= items.size()) {
        const std::size_t end = std::min(items.find(',', start), items.size());
        const std::string_view raw = items.substr(start, end - start);
        const std::string_view item = text::trim(raw);
        const auto value = parseValue(item);
        if (!value) {
          const std::size_t lead = static_cast<std::size_t>(item.data() - raw.data());
          throw InputError(item.empty()
                               ? "expected a value"
                               : "'" + std::string(item) + "' is no symbol, integer or real",
                           text::locate(whole, inner + start + lead, part.origin));
        }
        if (std::none_of(d.values.begin(), d.values.end(),
                         [&](const auto& v) { return sameValue(v, *value); })) {
          d.values.push_back(*value);
        }
        start = end + 1;
      }
    }
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace knowteam::solvers::simple
