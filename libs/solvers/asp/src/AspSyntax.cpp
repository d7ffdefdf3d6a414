#include "AspSyntax.hpp"

#include <clingo.hh>

#include "knowteam/kb/ClingoText.hpp"

namespace knowteam::solvers::asp {

namespace {

// What clingo parses a text into (the implicit #program left out).
struct Statements {
  std::size_t rules = 0;
  std::size_t optimisation = 0;
  std::size_t other = 0;
};

Statements parse(const std::string& program, std::string_view text, std::string_view origin,
                 const SyntaxError& fail) {
  Statements out;
  kb::MessageLog log;
  try {
    Clingo::parse_program(
        program.c_str(),
        [&](const Clingo::AST::Statement& s) {
          if (s.data.is<Clingo::AST::Rule>()) {
            ++out.rules;
          } else if (s.data.is<Clingo::AST::Minimize>()) {
            ++out.optimisation;
          } else if (!s.data.is<Clingo::AST::Program>()) {
            ++out.other;
          }
        },
        log.logger());
  } catch (const std::exception& e) {
    throw fail("clingo cannot parse '" + std::string(text) +
               "': " + kb::renameOrigin(log.joined(e.what()), origin));
  }
  return out;
}

}  // namespace

void checkRuleBody(std::string_view body, std::string_view origin, const SyntaxError& fail) {
  const auto parsed = parse("knowteam_check :- " + std::string(body) + ".", body, origin, fail);
  if (parsed.rules != 1 || parsed.optimisation != 0 || parsed.other != 0) {
    throw fail("'" + std::string(body) +
               "' is not one rule body (a conjunction of literals, without '.' or directives)");
  }
}

void checkOptimisation(std::string_view statement, std::string_view origin,
                       const SyntaxError& fail) {
  const auto parsed = parse(std::string(statement), statement, origin, fail);
  if (parsed.optimisation == 0 || parsed.rules != 0 || parsed.other != 0) {
    throw fail("'" + std::string(statement) + "' is not one #minimize or #maximize statement");
  }
}

}  // namespace knowteam::solvers::asp
