#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace knowteam::solvers::asp {

// The text of an ASP constraint (thesis ch. 7): a rule body, a conjunction of literals over the
// condition's variables written as ASP variables ("object(XHeavy), hasHandle(XHeavy)"), and
// optimisation statements over the same variables ("#minimize { W,X : weight(X,W) }.").
struct AspText {
  std::string body;
  std::vector<std::string> optimisation;

  // Splits a condition string: every line that starts with #minimize or #maximize is one
  // optimisation statement, the other lines together are the body (a final '.' is dropped).
  static AspText parse(std::string_view conditionString);
};

// Whether `name` is an ASP variable as clingo reads it: _*[A-Z][A-Za-z0-9_']* (not `_` alone).
bool isAspVariable(std::string_view name);

}  // namespace knowteam::solvers::asp
