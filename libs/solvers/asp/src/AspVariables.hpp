#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace knowteam::solvers::asp {

// Lexical work on ASP text: tokens are clingo's (strings and comments are skipped, `_` alone is
// anonymous), so renaming never touches a constant, a string or part of a longer name.

// `text` with every variable token replaced by rename(token); comments are dropped.
std::string renameVariables(std::string_view text,
                            const std::function<std::string(std::string_view)>& rename);

// The variable tokens of `text`, each once, in order of first occurrence.
std::vector<std::string> variablesOf(std::string_view text);

// Splits at `separator` where it is outside parentheses, braces, brackets and strings.
std::vector<std::string> splitOutside(std::string_view text, char separator);

}  // namespace knowteam::solvers::asp
