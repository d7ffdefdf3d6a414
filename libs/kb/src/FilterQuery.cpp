#include "knowteam/kb/FilterQuery.hpp"

#include <algorithm>
#include <set>

#include "knowteam/core/Error.hpp"
#include "knowteam/kb/ClingoText.hpp"

namespace knowteam::kb {

Clingo::Symbol wildcard() {
  return Clingo::Id("wildcard");
}

bool matchesTemplate(Clingo::Symbol pattern, Clingo::Symbol atom) {
  if (pattern.type() == Clingo::SymbolType::Function) {
    const auto patternArgs = pattern.arguments();
    if (patternArgs.size() == 0 && pattern.is_positive() && pattern == wildcard()) {
      return true;
    }
    if (atom.type() != Clingo::SymbolType::Function || pattern.name() != atom.name() ||
        pattern.is_positive() != atom.is_positive()) {
      return false;
    }
    const auto atomArgs = atom.arguments();
    if (patternArgs.size() != atomArgs.size()) {
      return false;
    }
    for (std::size_t i = 0; i < patternArgs.size(); ++i) {
      if (!matchesTemplate(patternArgs[i], atomArgs[i])) {
        return false;
      }
    }
    return true;
  }
  return pattern == atom;
}

const char* toString(Truth truth) {
  switch (truth) {
    case Truth::True:
      return "true";
    case Truth::False:
      return "false";
    case Truth::Unknown:
      break;
  }
  return "unknown";
}

FilterQuery::FilterQuery(std::vector<Clingo::Symbol> templates)
    : templates_(std::move(templates)) {}

FilterQuery FilterQuery::parse(std::string_view text) {
  std::vector<Clingo::Symbol> templates;
  for (const auto& piece : splitTopLevel(text)) {
    templates.push_back(parseSymbol(piece, "filter template"));
  }
  return FilterQuery(std::move(templates));
}

bool FilterQuery::matches(Clingo::Symbol atom) const {
  return std::any_of(templates_.begin(), templates_.end(),
                     [atom](Clingo::Symbol t) { return matchesTemplate(t, atom); });
}

std::vector<Clingo::Symbol> FilterQuery::apply(const IndexedModel& model) const {
  std::vector<Clingo::Symbol> out;
  for (auto pattern : templates_) {
    if (pattern == wildcard()) {
      out = model.symbols();
      break;
    }
    for (auto atom : model.withSignature(Signature::of(pattern))) {
      if (matchesTemplate(pattern, atom)) {
        out.push_back(atom);
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

FilterAnswer FilterQuery::apply(const std::vector<IndexedModel>& models) const {
  FilterAnswer answer;
  for (const auto& model : models) {
    answer.perModel.push_back(apply(model));
  }
  if (answer.perModel.empty()) {
    return answer;
  }
  answer.inAll = answer.perModel.front();
  for (const auto& matches : answer.perModel) {
    std::vector<Clingo::Symbol> both;
    std::set_intersection(answer.inAll.begin(), answer.inAll.end(), matches.begin(), matches.end(),
                          std::back_inserter(both));
    answer.inAll = std::move(both);
    std::vector<Clingo::Symbol> either;
    std::set_union(answer.inSome.begin(), answer.inSome.end(), matches.begin(), matches.end(),
                   std::back_inserter(either));
    answer.inSome = std::move(either);
  }
  return answer;
}

Truth truthValue(const std::vector<IndexedModel>& models, Clingo::Symbol literal) {
  if (models.empty() || literal.type() != Clingo::SymbolType::Function) {
    return Truth::Unknown;
  }
  const auto complement =
      Clingo::Function(literal.name(), literal.arguments(), !literal.is_positive());
  const bool allTrue = std::all_of(models.begin(), models.end(),
                                   [&](const IndexedModel& m) { return m.contains(literal); });
  if (allTrue) {
    return Truth::True;
  }
  const bool allFalse = std::all_of(models.begin(), models.end(),
                                    [&](const IndexedModel& m) { return m.contains(complement); });
  return allFalse ? Truth::False : Truth::Unknown;
}

}  // namespace knowteam::kb
