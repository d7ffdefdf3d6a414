#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "knowteam/core/Error.hpp"

namespace knowteam::solvers::asp {

// Makes the error for a message; the caller says where (a part's origin, a condition's file).
using SyntaxError = std::function<InputError(const std::string& message)>;

// Parses ASP text on its own, so that an error names the text's origin rather than the query it
// joins. A rule body must be one conjunction of literals (no '.' ending a rule inside it, no
// directives); an optimisation line must hold #minimize/#maximize statements only.
void checkRuleBody(std::string_view body, std::string_view origin, const SyntaxError& fail);
void checkOptimisation(std::string_view statement, std::string_view origin,
                       const SyntaxError& fail);

}  // namespace knowteam::solvers::asp
