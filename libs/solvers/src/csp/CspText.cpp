#include "CspText.hpp"

#include <regex>

#include "../text/PartVariables.hpp"
#include "../text/Statements.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/solvers/csp/ExpressionParser.hpp"
#include "knowteam/solvers/csp/Tape.hpp"

namespace knowteam::solvers::csp {

namespace {

// The comma of "lo, hi" outside parentheses; npos when there is none.
std::size_t topLevelComma(std::string_view text) {
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '(') {
      ++depth;
    } else if (text[i] == ')') {
      --depth;
    } else if (text[i] == ',' && depth == 0) {
      return i;
    }
  }
  return std::string_view::npos;
}

class Reader {
 public:
  Reader(const engine::ConstraintPart& part, CspBuilder& builder)
      : part_(part),
        builder_(builder),
        whole_(text::constraintText(part)),
        names_([this](std::string_view name) -> std::optional<Term> {
          if (const auto it = part_.names.find(name); it != part_.names.end()) {
            return builder_.term(it->second);
          }
          const auto vars = text::variablesNamed(part_, name);
          if (vars.size() != 1) {
            return std::nullopt;
          }
          return builder_.term(vars.front());
        }),
        constants_([](std::string_view) -> std::optional<Term> { return std::nullopt; }) {}

  void read() {
    for (const auto& statement : text::splitStatements(whole_)) {
      readStatement(statement);
    }
  }

 private:
  void readStatement(const text::Statement& s) {
    static const std::regex kDomain(R"(^(\s*)([A-Za-z_][A-Za-z0-9_]*)\s+in\s*\[([\s\S]*)\]\s*$)");
    static const std::regex kMaximise(R"(^(\s*)(maximise|maximize)(\s|\()[\s\S]*$)");
    const std::string statement(s.text);
    std::smatch m;
    if (std::regex_match(statement, m, kDomain)) {
      readDomain(s, m);
    } else if (std::regex_match(statement, m, kMaximise)) {
      const std::size_t keywordEnd = s.offset + static_cast<std::size_t>(m.position(3));
      const std::string text =
          text::masked(whole_, keywordEnd, s.offset + s.text.size() - keywordEnd);
      builder_.maximise(ExpressionParser(names_).parseTerm(text, builder_.origin()));
    } else {
      const std::string text = text::masked(whole_, s.offset, s.text.size());
      builder_.require(ExpressionParser(names_).parseFormula(text, builder_.origin()));
    }
  }

  void readDomain(const text::Statement& s, const std::smatch& m) {
    const std::string name = m.str(2);
    const auto vars = text::variablesNamed(part_, name);
    if (vars.empty()) {
      throw InputError("unknown variable '" + name + "'",
                       text::locate(whole_, s.offset + static_cast<std::size_t>(m.position(2)),
                                    builder_.origin()));
    }
    const std::size_t inner = s.offset + static_cast<std::size_t>(m.position(3));
    const std::string_view bounds = whole_.substr(inner, static_cast<std::size_t>(m.length(3)));
    const std::size_t comma = topLevelComma(bounds);
    if (comma == std::string_view::npos) {
      throw InputError("expected 'lo, hi' inside the brackets of the domain of '" + name + "'",
                       text::locate(whole_, inner, builder_.origin()));
    }
    const Domain domain{constant(inner, comma),
                        constant(inner + comma + 1, bounds.size() - comma - 1)};
    for (const auto* v : vars) {
      builder_.domain(v, domain);
    }
  }

  double constant(std::size_t offset, std::size_t length) const {
    const Term t = ExpressionParser(constants_)
                       .parseTerm(text::masked(whole_, offset, length), builder_.origin());
    return Tape(t).value({});
  }

  const engine::ConstraintPart& part_;
  CspBuilder& builder_;
  std::string_view whole_;
  ExpressionParser::Resolver names_;
  ExpressionParser::Resolver constants_;
};

}  // namespace

void readCspText(const engine::ConstraintPart& part, CspBuilder& builder) {
  Reader(part, builder).read();
}

}  // namespace knowteam::solvers::csp
