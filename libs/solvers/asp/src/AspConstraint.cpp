#include "knowteam/solvers/asp/AspConstraint.hpp"

namespace knowteam::solvers::asp {

std::string aspVariable(const engine::SolverVariable& variable) {
  return "KT_" + std::to_string(variable.description().index);
}

AspConstraint::AspConstraint(AspText text)
    : builder_([text = std::move(text)](const engine::ConstraintPart&) { return text; }) {}

AspConstraint::AspConstraint(Builder builder) : builder_(std::move(builder)) {}

}  // namespace knowteam::solvers::asp
