#include "knowteam/dialogue/GuardedProgram.hpp"

#include <sstream>

#include "knowteam/core/Error.hpp"
#include "knowteam/kb/ClingoText.hpp"
#include "knowteam/kb/ExtensionRewriter.hpp"

namespace knowteam::dialogue {

namespace {

namespace ast = Clingo::AST;

ast::BodyLiteral guardLiteral(const Clingo::Location& at, Clingo::Symbol guard) {
  return ast::BodyLiteral{at, ast::Sign::None,
                          ast::Literal{at, ast::Sign::None, ast::Term{at, guard}}};
}

const char* refusedKind(const ast::Statement& s) {
  if (s.data.is<ast::Definition>())
    return "#const";
  if (s.data.is<ast::ShowSignature>() || s.data.is<ast::ShowTerm>())
    return "#show";
  if (s.data.is<ast::Script>())
    return "#script";
  if (s.data.is<ast::Program>())
    return "#program";
  if (s.data.is<ast::External>())
    return "#external";
  if (s.data.is<ast::Edge>())
    return "#edge";
  if (s.data.is<ast::Heuristic>())
    return "#heuristic";
  if (s.data.is<ast::ProjectAtom>() || s.data.is<ast::ProjectSignature>())
    return "#project";
  if (s.data.is<ast::TheoryDefinition>())
    return "#theory";
  if (s.data.is<ast::Defined>())
    return "#defined";
  return nullptr;
}

}  // namespace

GuardedProgram guardProgram(std::string_view rules, Clingo::Symbol guard, std::string_view origin) {
  return guardProgram(rules, guard, origin, GuardOptions{});
}

GuardedProgram guardProgram(std::string_view rules, Clingo::Symbol guard, std::string_view origin,
                            const GuardOptions& options) {
  kb::MessageLog messages;
  std::vector<ast::Statement> statements;
  const std::string text(rules);
  try {
    Clingo::parse_program(
        text.c_str(), [&](const ast::Statement& s) { statements.push_back(s); }, messages.logger());
  } catch (const std::exception& e) {
    throw InputError(kb::renameOrigin(messages.joined(e.what()), origin));
  }

  GuardedProgram out;
  std::ostringstream program;
  program << "#external " << guard << ".\n";
  bool first = true;
  for (auto& s : statements) {
    // The parser opens every text with an implicit `#program base.`
    if (first && s.data.is<ast::Program>() &&
        std::string_view(s.data.get<ast::Program>().name) == "base" &&
        s.data.get<ast::Program>().parameters.empty()) {
      first = false;
      continue;
    }
    first = false;
    const bool allowed =
        (options.allowExternals && s.data.is<ast::External>()) ||
        (options.allowShow && (s.data.is<ast::ShowSignature>() || s.data.is<ast::ShowTerm>()));
    if (const char* kind = allowed ? nullptr : refusedKind(s)) {
      throw InputError(
          std::string(kind) +
              " cannot be taught: only rules, facts, constraints "
              "and optimisation statements",
          Location(std::string(origin), s.location.begin_line(), s.location.begin_column()));
    }
    const auto mentioned = mentionsOf(s, origin);  // before the guard joins the body
    out.mentions.insert(out.mentions.end(), mentioned.begin(), mentioned.end());
    if (s.data.is<ast::Rule>()) {
      auto& rule = s.data.get<ast::Rule>();
      for (const auto& sig : kb::headSignatures(rule)) {
        out.heads.push_back(sig);
      }
      rule.body.push_back(guardLiteral(s.location, guard));
    } else if (s.data.is<ast::Minimize>()) {
      s.data.get<ast::Minimize>().body.push_back(guardLiteral(s.location, guard));
    }
    program << s << "\n";
  }
  out.text = program.str();
  return out;
}

}  // namespace knowteam::dialogue
