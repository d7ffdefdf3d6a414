#include "AspValue.hpp"

namespace knowteam::solvers::asp {

engine::SolverValue toSolverValue(Clingo::Symbol symbol) {
  switch (symbol.type()) {
    case Clingo::SymbolType::Number:
      return engine::SolverValue::integer(symbol.number());
    case Clingo::SymbolType::String:
      return engine::SolverValue::symbol(symbol.string());
    default:
      return engine::SolverValue::symbol(symbol.to_string());
  }
}

}  // namespace knowteam::solvers::asp
