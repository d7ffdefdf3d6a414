#include "knowteam/dialogue/ProgramMentions.hpp"

#include <string>
#include <utility>

namespace knowteam::dialogue {

namespace {

namespace ast = Clingo::AST;

Location locationOf(const Clingo::Location& at, std::string_view origin) {
  return Location(std::string(origin), at.begin_line(), at.begin_column());
}

std::pair<std::size_t, std::size_t> start(const Clingo::Location& at) {
  return {at.begin_line(), at.begin_column()};
}

StatementKind kindOf(const ast::Rule& rule) {
  if (rule.head.data.is<ast::Literal>()) {
    const auto& head = rule.head.data.get<ast::Literal>();
    if (head.data.is<ast::Boolean>() && !head.data.get<ast::Boolean>().value) {
      return StatementKind::Constraint;  // `:- body.` has the head #false
    }
    if (rule.body.empty()) {
      return StatementKind::Fact;
    }
  }
  return StatementKind::Rule;
}

// clingo's AST makes every #minimize/#maximize element a weak constraint of its own; only the text
// tells them apart: a weak constraint's body comes before its weight (`:~ p. [1@0]`), an element's
// condition after it (`#minimize{1@0 : p}`). Without a body nothing is mentioned either way.
StatementKind kindOf(const ast::Minimize& minimize) {
  const bool bodyFirst = !minimize.body.empty() &&
                         start(minimize.body.front().location) < start(minimize.weight.location);
  return bodyFirst ? StatementKind::WeakConstraint : StatementKind::Minimize;
}

// Records the predicate of every atom in one statement. It is the visitor of clingo's AST
// variants (Variant::accept calls `visit`), so a kind of literal it does not handle does not
// compile.
class Collector {
 public:
  Collector(StatementKind kind, std::string_view origin, const Clingo::Location& at)
      : kind_(kind), origin_(origin), where_(locationOf(at, origin)) {}

  std::vector<Mention> take() { return std::move(mentions_); }

  void head(const ast::HeadLiteral& head) { head.data.accept(*this, head.location); }
  void body(const std::vector<ast::BodyLiteral>& body) {
    for (const auto& literal : body) {
      literal.data.accept(*this, literal.location);
    }
  }

  // Only atoms name predicates; #true, #false and comparisons (X < Y, X = 1..5) do not.
  void visit(const ast::Literal& literal, const Clingo::Location&) {
    literal.data.accept(*this, literal.location);
  }
  void visit(const ast::Term& atom, const Clingo::Location&) { this->atom(atom, true); }
  void visit(const ast::Boolean&, const Clingo::Location&) {}
  void visit(const ast::Comparison&, const Clingo::Location&) {}
  void visit(const ast::CSPLiteral&, const Clingo::Location& at) { refuse(at, "CSP literals"); }

  // `p : q` in heads and bodies; elements of choices, disjunctions and aggregates.
  void visit(const ast::ConditionalLiteral& literal, const Clingo::Location& at) {
    visit(literal.literal, at);
    for (const auto& condition : literal.condition) {
      visit(condition, at);
    }
  }
  void visit(const ast::Disjunction& disjunction, const Clingo::Location& at) {
    for (const auto& element : disjunction.elements) {
      visit(element, at);
    }
  }
  void visit(const ast::Aggregate& aggregate, const Clingo::Location& at) {
    for (const auto& element : aggregate.elements) {
      visit(element, at);
    }
  }
  void visit(const ast::HeadAggregate& aggregate, const Clingo::Location& at) {
    for (const auto& element : aggregate.elements) {
      visit(element.condition, at);
    }
  }
  void visit(const ast::BodyAggregate& aggregate, const Clingo::Location& at) {
    for (const auto& element : aggregate.elements) {
      for (const auto& condition : element.condition) {
        visit(condition, at);
      }
    }
  }
  void visit(const ast::TheoryAtom&, const Clingo::Location& at) { refuse(at, "theory atoms"); }
  void visit(const ast::Disjoint&, const Clingo::Location& at) {
    refuse(at, "#disjoint constraints");
  }

 private:
  // An atom's term: `p(..)` or a constant, `-p(..)` classically negated, `p(1;2)` as a pool.
  // Function terms among the arguments are terms, not predicates.
  void atom(const ast::Term& term, bool positive) {
    if (term.data.is<ast::Function>() && !term.data.get<ast::Function>().external) {
      const auto& f = term.data.get<ast::Function>();
      add(kb::Signature{Clingo::add_string(f.name), f.arguments.size(), positive});
    } else if (term.data.is<Clingo::Symbol>() &&
               term.data.get<Clingo::Symbol>().type() == Clingo::SymbolType::Function) {
      const auto s = term.data.get<Clingo::Symbol>();
      add(kb::Signature{s.name(), s.arguments().size(), s.is_positive() == positive});
    } else if (term.data.is<ast::UnaryOperation>() &&
               term.data.get<ast::UnaryOperation>().unary_operator == ast::UnaryOperator::Minus) {
      atom(term.data.get<ast::UnaryOperation>().argument, !positive);
    } else if (term.data.is<ast::Pool>()) {
      for (const auto& alternative : term.data.get<ast::Pool>().arguments) {
        atom(alternative, positive);
      }
    } else {
      refuse(term.location, "atoms that name no predicate");  // fail closed
    }
  }

  void add(const kb::Signature& predicate) {
    mentions_.push_back(Mention{predicate, kind_, where_});
  }

  [[noreturn]] void refuse(const Clingo::Location& at, const char* what) const {
    throw InputError(std::string(what) +
                         " cannot be taught: access control checks the predicates of atoms, and "
                         "these name none",
                     locationOf(at, origin_));
  }

  StatementKind kind_;
  std::string_view origin_;
  Location where_;
  std::vector<Mention> mentions_;
};

}  // namespace

const char* toString(StatementKind kind) {
  switch (kind) {
    case StatementKind::Fact:
      return "fact";
    case StatementKind::Rule:
      return "rule";
    case StatementKind::Constraint:
      return "constraint";
    case StatementKind::WeakConstraint:
      return "weak constraint";
    case StatementKind::Minimize:
      return "#minimize/#maximize element";
  }
  return "statement";
}

std::vector<Mention> mentionsOf(const Clingo::AST::Statement& statement, std::string_view origin) {
  if (statement.data.is<ast::Rule>()) {
    const auto& rule = statement.data.get<ast::Rule>();
    Collector collector(kindOf(rule), origin, statement.location);
    collector.head(rule.head);
    collector.body(rule.body);
    return collector.take();
  }
  if (statement.data.is<ast::Minimize>()) {
    const auto& minimize = statement.data.get<ast::Minimize>();
    const StatementKind kind = kindOf(minimize);
    // clingo places every element of one #minimize where the first begins; its weight is where
    // the element itself begins.
    Collector collector(
        kind, origin,
        kind == StatementKind::Minimize ? minimize.weight.location : statement.location);
    collector.body(minimize.body);  // weights, priorities and tuples are terms
    return collector.take();
  }
  return {};
}

}  // namespace knowteam::dialogue
