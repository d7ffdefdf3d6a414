#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "knowteam/core/Error.hpp"

namespace knowteam::solvers::text {

// One statement of a condition's constraint text (statements are separated by ';').
struct Statement {
  std::string_view text;   // the statement, untrimmed
  std::size_t offset = 0;  // of text in the whole condition text
};

// The non-blank statements of `text`, in order.
std::vector<Statement> splitStatements(std::string_view whole);

// `whole` up to offset + length, with everything before offset blanked (newlines kept): handed to
// a parser, its line and column numbers are those of the whole condition text.
std::string masked(std::string_view whole, std::size_t offset, std::size_t length);

// The 1-based line and column of `offset` in `whole`.
Location locate(std::string_view whole, std::size_t offset, const std::string& origin);

std::string_view trim(std::string_view text);
bool isIdentifier(std::string_view text);

}  // namespace knowteam::solvers::text
