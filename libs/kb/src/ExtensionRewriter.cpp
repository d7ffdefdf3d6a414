#include "knowteam/kb/ExtensionRewriter.hpp"

#include <algorithm>
#include <sstream>

#include "knowteam/kb/ClingoText.hpp"

namespace knowteam::kb {

namespace AST = Clingo::AST;

namespace {

// Signatures of the atom(s) a literal's term stands for; a pool stands for several.
void atomSignatures(const AST::Term& term, bool positive, std::vector<Signature>& out) {
  if (term.data.is<Clingo::Symbol>()) {
    const auto s = term.data.get<Clingo::Symbol>();
    if (s.type() == Clingo::SymbolType::Function) {
      out.push_back(Signature{s.name(), s.arguments().size(), s.is_positive() == positive});
    }
  } else if (term.data.is<AST::Function>()) {
    const auto& f = term.data.get<AST::Function>();
    if (!f.external && f.name[0] != '\0') {
      out.push_back(Signature{Clingo::add_string(f.name), f.arguments.size(), positive});
    }
  } else if (term.data.is<AST::UnaryOperation>()) {
    const auto& op = term.data.get<AST::UnaryOperation>();
    if (op.unary_operator == AST::UnaryOperator::Minus) {
      atomSignatures(op.argument, !positive, out);
    }
  } else if (term.data.is<AST::Pool>()) {
    for (const auto& alternative : term.data.get<AST::Pool>().arguments) {
      atomSignatures(alternative, positive, out);
    }
  }
}

void headLiteralSignatures(const AST::Literal& literal, std::vector<Signature>& out) {
  if (literal.data.is<AST::Term>()) {
    atomSignatures(literal.data.get<AST::Term>(), true, out);
  }
}

std::string signatureText(const Signature& s) {
  return std::string(s.positive ? "" : "-") + s.name + "/" + std::to_string(s.arity);
}

InputError unsupported(const Clingo::Location& where, std::string_view what,
                       std::string_view origin) {
  std::string message = std::string(origin) + ":" + std::to_string(where.begin_line()) + ":" +
                        std::to_string(where.begin_column()) +
                        ": error: an extension query cannot contain " + std::string(what);
  return clingoInputError(std::move(message), origin, "extension query");
}

class Rewriter {
 public:
  Rewriter(QueryId id, std::string_view origin)
      : origin_(origin),
        name_(Clingo::add_string(("query" + std::to_string(id)).c_str())),
        guard_(Clingo::Id(("extQuery" + std::to_string(id)).c_str())) {}

  RewrittenQuery run(std::vector<AST::Statement> statements) {
    std::vector<AST::Statement> kept;
    for (auto& statement : statements) {
      if (keep(statement)) {
        kept.push_back(std::move(statement));
      }
    }
    for (const auto& statement : kept) {
      if (statement.data.is<AST::Rule>()) {
        collectHeads(statement.data.get<AST::Rule>().head);
      }
    }
    std::sort(heads_.begin(), heads_.end(), [](const Signature& a, const Signature& b) {
      return signatureText(a) < signatureText(b);
    });
    heads_.erase(std::unique(heads_.begin(), heads_.end()), heads_.end());

    RewrittenQuery out;
    out.section = name_;
    out.guard = guard_;
    out.heads = heads_;
    const Clingo::Location at = generatedLocation();
    out.program.push_back({at, AST::Program{name_, {}}});
    out.program.push_back(
        {at, AST::External{AST::Term{at, guard_}, {}, AST::Term{at, Clingo::Id("false")}}});
    for (auto& statement : kept) {
      rewrite(statement);
      out.program.push_back(std::move(statement));
    }
    for (const auto& head : heads_) {
      out.program.push_back(capturingRule(head));
    }
    return out;
  }

 private:
  // Drops #show and the implicit `#program base.`; refuses what a query cannot hold.
  bool keep(const AST::Statement& statement) const {
    const auto& where = statement.location;
    if (statement.data.is<AST::Rule>() || statement.data.is<AST::Minimize>()) {
      return true;
    }
    if (statement.data.is<AST::ShowSignature>() || statement.data.is<AST::ShowTerm>()) {
      return false;
    }
    if (statement.data.is<AST::Program>()) {
      const auto& program = statement.data.get<AST::Program>();
      if (std::string_view(program.name) == "base" && program.parameters.empty()) {
        return false;
      }
      throw unsupported(where, "#program (a query is one section of its own)", origin_);
    }
    if (statement.data.is<AST::External>()) {
      throw unsupported(where, "#external (declare externals in a section)", origin_);
    }
    if (statement.data.is<AST::Definition>()) {
      throw unsupported(where, "#const", origin_);
    }
    if (statement.data.is<AST::Script>()) {
      throw unsupported(where, "#script", origin_);
    }
    throw unsupported(where, "this statement (theory, heuristic, edge or projection)", origin_);
  }

  void collectHeads(const AST::HeadLiteral& head) {
    if (head.data.is<AST::TheoryAtom>()) {
      throw unsupported(head.location, "theory atoms", origin_);
    }
    const auto found = headSignatures(AST::Rule{head, {}});
    heads_.insert(heads_.end(), found.begin(), found.end());
  }

  bool isHead(const AST::Term& term) const {
    std::vector<Signature> found;
    atomSignatures(term, true, found);
    return found.size() == 1 &&
           std::find(heads_.begin(), heads_.end(), found.front()) != heads_.end();
  }

  // Encapsulates a head literal's term; pools alternative by alternative.
  void wrap(AST::Term& term) const {
    if (term.data.is<AST::Pool>()) {
      for (auto& alternative : term.data.get<AST::Pool>().arguments) {
        wrap(alternative);
      }
      return;
    }
    if (isHead(term)) {
      AST::Term inner = term;
      term = AST::Term{inner.location, AST::Function{name_, {inner}, false}};
    }
  }

  void rewrite(AST::Literal& literal) const {
    if (literal.data.is<AST::Term>()) {
      wrap(literal.data.get<AST::Term>());
    } else if (literal.data.is<AST::CSPLiteral>()) {
      throw unsupported(literal.location, "CSP literals", origin_);
    }
  }

  void rewrite(AST::ConditionalLiteral& conditional) const {
    rewrite(conditional.literal);
    for (auto& l : conditional.condition) {
      rewrite(l);
    }
  }

  void rewrite(AST::HeadLiteral& head) const {
    if (head.data.is<AST::Literal>()) {
      rewrite(head.data.get<AST::Literal>());
    } else if (head.data.is<AST::Disjunction>()) {
      for (auto& e : head.data.get<AST::Disjunction>().elements) {
        rewrite(e);
      }
    } else if (head.data.is<AST::Aggregate>()) {
      for (auto& e : head.data.get<AST::Aggregate>().elements) {
        rewrite(e);
      }
    } else if (head.data.is<AST::HeadAggregate>()) {
      for (auto& e : head.data.get<AST::HeadAggregate>().elements) {
        rewrite(e.condition);
      }
    }
  }

  void rewrite(std::vector<AST::BodyLiteral>& body, const Clingo::Location& at) const {
    for (auto& b : body) {
      if (b.data.is<AST::Literal>()) {
        rewrite(b.data.get<AST::Literal>());
      } else if (b.data.is<AST::ConditionalLiteral>()) {
        rewrite(b.data.get<AST::ConditionalLiteral>());
      } else if (b.data.is<AST::Aggregate>()) {
        for (auto& e : b.data.get<AST::Aggregate>().elements) {
          rewrite(e);
        }
      } else if (b.data.is<AST::BodyAggregate>()) {
        for (auto& e : b.data.get<AST::BodyAggregate>().elements) {
          for (auto& l : e.condition) {
            rewrite(l);
          }
        }
      } else {
        throw unsupported(b.location, "theory atoms or disjoint constraints", origin_);
      }
    }
    body.push_back(guardLiteral(at));
  }

  void rewrite(AST::Statement& statement) const {
    if (statement.data.is<AST::Rule>()) {
      auto& rule = statement.data.get<AST::Rule>();
      rewrite(rule.head);
      rewrite(rule.body, statement.location);
    } else {
      rewrite(statement.data.get<AST::Minimize>().body, statement.location);
    }
  }

  AST::BodyLiteral guardLiteral(const Clingo::Location& at) const {
    return AST::BodyLiteral{at, AST::Sign::None,
                            AST::Literal{at, AST::Sign::None, AST::Term{at, guard_}}};
  }

  // query<N>(p(X1,...,Xk)) :- p(X1,...,Xk), extQuery<N>.
  AST::Statement capturingRule(const Signature& head) const {
    const Clingo::Location at = generatedLocation();
    AST::Term atom{at, Clingo::Id(head.name)};
    if (head.arity > 0) {
      std::vector<AST::Term> args;
      for (std::size_t i = 1; i <= head.arity; ++i) {
        args.push_back(
            AST::Term{at, AST::Variable{Clingo::add_string(("X" + std::to_string(i)).c_str())}});
      }
      atom = AST::Term{at, AST::Function{head.name, std::move(args), false}};
    }
    if (!head.positive) {
      atom = AST::Term{at, AST::UnaryOperation{AST::UnaryOperator::Minus, atom}};
    }
    AST::Term wrapped{at, AST::Function{name_, {atom}, false}};
    std::vector<AST::BodyLiteral> body{
        AST::BodyLiteral{at, AST::Sign::None, AST::Literal{at, AST::Sign::None, atom}},
        guardLiteral(at)};
    return AST::Statement{
        at, AST::Rule{AST::HeadLiteral{at, AST::Literal{at, AST::Sign::None, wrapped}},
                      std::move(body)}};
  }

  Clingo::Location generatedLocation() const {
    const char* file = Clingo::add_string(origin_.c_str());
    return Clingo::Location{file, file, 1, 1, 1, 1};
  }

  std::string origin_;
  const char* name_;
  Clingo::Symbol guard_;
  std::vector<Signature> heads_;
};

}  // namespace

std::vector<Signature> headSignatures(const AST::Rule& rule) {
  std::vector<Signature> out;
  const auto& head = rule.head;
  if (head.data.is<AST::Literal>()) {
    headLiteralSignatures(head.data.get<AST::Literal>(), out);
  } else if (head.data.is<AST::Disjunction>()) {
    for (const auto& e : head.data.get<AST::Disjunction>().elements) {
      headLiteralSignatures(e.literal, out);
    }
  } else if (head.data.is<AST::Aggregate>()) {
    for (const auto& e : head.data.get<AST::Aggregate>().elements) {
      headLiteralSignatures(e.literal, out);
    }
  } else if (head.data.is<AST::HeadAggregate>()) {
    for (const auto& e : head.data.get<AST::HeadAggregate>().elements) {
      headLiteralSignatures(e.condition.literal, out);
    }
  }
  return out;
}

std::string RewrittenQuery::text() const {
  std::ostringstream out;
  for (const auto& statement : program) {
    out << statement << "\n";
  }
  return out.str();
}

std::optional<Clingo::Symbol> RewrittenQuery::unwrap(Clingo::Symbol atom) const {
  if (atom.type() == Clingo::SymbolType::Function && atom.is_positive() &&
      std::string_view(atom.name()) == section && atom.arguments().size() == 1) {
    return atom.arguments()[0];
  }
  return std::nullopt;
}

RewrittenQuery rewriteExtensionQuery(std::string_view rules, QueryId id, std::string_view origin) {
  std::vector<AST::Statement> statements;
  MessageLog log;
  std::string text(rules);
  try {
    Clingo::parse_program(
        text.c_str(), [&](const AST::Statement& s) { statements.push_back(s); }, log.logger());
  } catch (const std::exception& e) {
    throw clingoInputError(renameOrigin(log.joined(e.what()), origin), origin, "extension query");
  }
  return Rewriter(id, origin).run(std::move(statements));
}

}  // namespace knowteam::kb
