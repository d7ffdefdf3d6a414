#pragma once

#include <clingo.hh>

#include <string_view>
#include <vector>

#include "knowteam/kb/IndexedModel.hpp"

namespace knowteam::kb {

// The term that matches any term at its position, whatever its arity or nesting (thesis §7.2).
Clingo::Symbol wildcard();

// Whether `atom` matches `pattern`: equal, except that `wildcard` in the pattern matches any
// term. Classical negation is part of the match: p(wildcard) does not match -p(a).
bool matchesTemplate(Clingo::Symbol pattern, Clingo::Symbol atom);

enum class Truth { True, False, Unknown };
const char* toString(Truth truth);

// Matches of a filter query per model and over all models.
struct FilterAnswer {
  std::vector<std::vector<Clingo::Symbol>> perModel;  // in model order, each sorted
  std::vector<Clingo::Symbol> inAll;                  // matched in every model (cautious), sorted
  std::vector<Clingo::Symbol> inSome;                 // matched in at least one (brave), sorted
};

// A filter query: template literals matched against the atoms of a model (thesis §7.2).
class FilterQuery {
 public:
  FilterQuery() = default;
  explicit FilterQuery(std::vector<Clingo::Symbol> templates);
  // Templates in clingo syntax separated by spaces or commas outside parentheses, e.g.
  // "a(wildcard) -b(1, wildcard)". Throws knowteam::InputError with clingo's message.
  static FilterQuery parse(std::string_view text);

  const std::vector<Clingo::Symbol>& templates() const { return templates_; }
  bool matches(Clingo::Symbol atom) const;
  // Matching atoms of one model, sorted, without duplicates. A template whose top level is a
  // wildcard scans the whole model; every other template only its signature's atoms.
  std::vector<Clingo::Symbol> apply(const IndexedModel& model) const;
  FilterAnswer apply(const std::vector<IndexedModel>& models) const;

 private:
  std::vector<Clingo::Symbol> templates_;
};

// A ground literal's truth value over models: True if every model holds it, False if every model
// holds its classical complement, Unknown otherwise (also when there is no model).
Truth truthValue(const std::vector<IndexedModel>& models, Clingo::Symbol literal);

}  // namespace knowteam::kb
