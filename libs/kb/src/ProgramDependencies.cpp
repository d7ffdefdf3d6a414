#include "knowteam/kb/ProgramDependencies.hpp"

#include <algorithm>

namespace knowteam::kb {

namespace {

namespace AST = Clingo::AST;

std::optional<Clingo::Symbol> groundArgument(const AST::Term& term) {
  if (term.data.is<Clingo::Symbol>()) {
    return term.data.get<Clingo::Symbol>();
  }
  return std::nullopt;
}

// The atoms a term stands for when it is used as an atom (pools give several).
void atomPatterns(const AST::Term& term, std::vector<AtomPattern>& out) {
  if (term.data.is<Clingo::Symbol>()) {
    const auto s = term.data.get<Clingo::Symbol>();
    if (s.type() == Clingo::SymbolType::Function) {
      AtomPattern p{s.name(), {}};
      for (auto a : s.arguments()) {
        p.args.emplace_back(a);
      }
      out.push_back(std::move(p));
    }
  } else if (term.data.is<AST::Function>()) {
    const auto& f = term.data.get<AST::Function>();
    if (!f.external && f.name[0] != '\0') {
      AtomPattern p{Clingo::add_string(f.name), {}};
      for (const auto& a : f.arguments) {
        p.args.push_back(groundArgument(a));
      }
      out.push_back(std::move(p));
    }
  } else if (term.data.is<AST::UnaryOperation>()) {
    const auto& op = term.data.get<AST::UnaryOperation>();
    if (op.unary_operator == AST::UnaryOperator::Minus) {
      atomPatterns(op.argument, out);
    }
  } else if (term.data.is<AST::Pool>()) {
    for (const auto& alternative : term.data.get<AST::Pool>().arguments) {
      atomPatterns(alternative, out);
    }
  }
}

class Collector {
 public:
  explicit Collector(StatementDependencies& d) : d_(d) {}

  void literal(const AST::Literal& l, std::vector<AtomPattern>& into) {
    if (l.data.is<AST::Term>()) {
      atomPatterns(l.data.get<AST::Term>(), into);
    } else if (l.data.is<AST::CSPLiteral>()) {
      d_.opaque = true;
    }
  }
  void reads(const std::vector<AST::Literal>& condition) {
    for (const auto& l : condition) {
      literal(l, d_.reads);
    }
  }
  void conditional(const AST::ConditionalLiteral& c, std::vector<AtomPattern>& literalInto) {
    literal(c.literal, literalInto);
    reads(c.condition);
  }

  void body(const std::vector<AST::BodyLiteral>& body) {
    for (const auto& b : body) {
      if (b.data.is<AST::Literal>()) {
        literal(b.data.get<AST::Literal>(), d_.reads);
      } else if (b.data.is<AST::ConditionalLiteral>()) {
        conditional(b.data.get<AST::ConditionalLiteral>(), d_.reads);
      } else if (b.data.is<AST::Aggregate>()) {
        for (const auto& e : b.data.get<AST::Aggregate>().elements) {
          conditional(e, d_.reads);
        }
      } else if (b.data.is<AST::BodyAggregate>()) {
        for (const auto& e : b.data.get<AST::BodyAggregate>().elements) {
          reads(e.condition);
        }
      } else {
        d_.opaque = true;  // theory atoms, disjoint
      }
    }
  }

  void head(const AST::HeadLiteral& h) {
    if (h.data.is<AST::Literal>()) {
      literal(h.data.get<AST::Literal>(), d_.defines);
    } else if (h.data.is<AST::Disjunction>()) {
      for (const auto& e : h.data.get<AST::Disjunction>().elements) {
        conditional(e, d_.defines);
      }
    } else if (h.data.is<AST::Aggregate>()) {
      for (const auto& e : h.data.get<AST::Aggregate>().elements) {
        conditional(e, d_.defines);
      }
    } else if (h.data.is<AST::HeadAggregate>()) {
      for (const auto& e : h.data.get<AST::HeadAggregate>().elements) {
        conditional(e.condition, d_.defines);
      }
    } else {
      d_.opaque = true;  // theory atoms
    }
  }

  void statement(const AST::Statement& s) {
    const auto& data = s.data;
    if (data.is<AST::Rule>()) {
      head(data.get<AST::Rule>().head);
      body(data.get<AST::Rule>().body);
    } else if (data.is<AST::Minimize>()) {
      body(data.get<AST::Minimize>().body);
    } else if (data.is<AST::External>()) {
      atomPatterns(data.get<AST::External>().atom, d_.defines);
      body(data.get<AST::External>().body);
    } else if (data.is<AST::ShowTerm>()) {
      body(data.get<AST::ShowTerm>().body);
    } else if (data.is<AST::Heuristic>()) {
      atomPatterns(data.get<AST::Heuristic>().atom, d_.reads);
      body(data.get<AST::Heuristic>().body);
    } else if (data.is<AST::ProjectAtom>()) {
      atomPatterns(data.get<AST::ProjectAtom>().atom, d_.reads);
      body(data.get<AST::ProjectAtom>().body);
    } else if (data.is<AST::Edge>()) {
      body(data.get<AST::Edge>().body);
    } else if (data.is<AST::Definition>() || data.is<AST::Script>() ||
               data.is<AST::TheoryDefinition>()) {
      d_.opaque = true;
    }
    // #show p/1, #project p/1, #defined p/1: they make nothing true and read no atom.
  }

 private:
  StatementDependencies& d_;
};

}  // namespace

bool AtomPattern::mayMatch(const AtomPattern& other) const {
  if (name != other.name || args.size() != other.args.size()) {
    return false;
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] && other.args[i] && *args[i] != *other.args[i]) {
      return false;
    }
  }
  return true;
}

AtomPattern AtomPattern::instantiated(const std::vector<Clingo::Symbol>& params,
                                      const std::vector<Clingo::Symbol>& values) const {
  AtomPattern out = *this;
  for (auto& a : out.args) {
    if (!a) {
      continue;
    }
    const auto it = std::find(params.begin(), params.end(), *a);
    if (it != params.end()) {
      const auto index = static_cast<std::size_t>(it - params.begin());
      a = index < values.size() ? std::optional(values[index]) : std::nullopt;
    } else if (a->type() == Clingo::SymbolType::Function && !a->arguments().empty()) {
      a.reset();  // a compound term may hold a parameter deeper down: any term
    }
  }
  return out;
}

std::vector<StatementDependencies> programDependencies(std::string_view text,
                                                       const std::string& section,
                                                       const std::vector<std::string>& params) {
  std::vector<Clingo::Symbol> paramSymbols;
  for (const auto& p : params) {
    paramSymbols.push_back(Clingo::Id(p.c_str()));
  }
  std::vector<StatementDependencies> out;
  std::string current = section;
  std::vector<Clingo::Symbol> currentParams = paramSymbols;
  bool first = true;
  const std::string copy(text);
  Clingo::parse_program(copy.c_str(), [&](const AST::Statement& s) {
    if (s.data.is<AST::Program>()) {
      const auto& program = s.data.get<AST::Program>();
      // The parser opens every text with an implicit `#program base.`: that is `section` here.
      if (!(first && std::string_view(program.name) == "base" && program.parameters.empty())) {
        current = program.name;
        currentParams.clear();
        for (const auto& id : program.parameters) {
          currentParams.push_back(Clingo::Id(id.id));
        }
      }
      first = false;
      return;
    }
    first = false;
    StatementDependencies d;
    d.section = current;
    d.params = currentParams;
    Collector(d).statement(s);
    out.push_back(std::move(d));
  });
  return out;
}

}  // namespace knowteam::kb
