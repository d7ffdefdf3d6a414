#pragma once

#include <clingo.hh>

#include "knowteam/engine/constraints/SolverValue.hpp"

namespace knowteam::solvers::asp {

// A clingo symbol as a solver value: a number as an integer, a string as a symbol of its text,
// everything else (constants, functions, #inf/#sup) as a symbol in clingo syntax.
engine::SolverValue toSolverValue(Clingo::Symbol symbol);

}  // namespace knowteam::solvers::asp
