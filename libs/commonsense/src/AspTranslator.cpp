#include "knowteam/commonsense/AspTranslator.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "knowteam/commonsense/AspName.hpp"
#include "knowteam/commonsense/ConceptUri.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {

const char* toString(AntonymMode mode) {
  switch (mode) {
    case AntonymMode::Off:
      return "off";
    case AntonymMode::KeepHighestWeight:
      return "keep-highest";
    case AntonymMode::Externals:
      return "externals";
  }
  return "?";
}

AspTranslator::AspTranslator(ConceptStore& store, TranslationOptions options)
    : store_(store),
      options_(std::move(options)),
      normaliser_(ConceptNormaliser::Options{options_.normalise, options_.normalise}) {
  if (!(options_.weightScale > 0) || !std::isfinite(options_.weightScale)) {
    throw InputError("the weight scale must be a positive number");
  }
}

int AspTranslator::weight(double w) const {
  const double scaled = std::round(w * options_.weightScale);
  // clingo integers are 32-bit; ConceptNet's weights stay far below this anyway.
  return static_cast<int>(std::clamp(scaled, 1.0, 1.0e9));
}

std::string AspTranslator::atom(const Edge& e) const {
  return commonsensePredicate(e.rel) + "(" + constant(e.start) + "," + constant(e.end) + "," +
         std::to_string(weight(e.weight)) + ")";
}

std::string AspTranslator::constant(const std::string& uri) const {
  const auto c = ConceptUri::parse(uri);
  if (!c) {
    throw InputError("not a concept URI: '" + uri + "'");
  }
  return toAspConstant(normaliser_.normaliseText(c->text));
}

std::string AspTranslator::conceptOf(const std::string& constant, const std::string& language) {
  return "/c/" + language + "/" + fromAspConstant(constant);
}

std::vector<AntonymConflict> AspTranslator::findConflicts(const std::vector<Edge>& edges) {
  // (relation, start constant) -> edges, for the relations that attach adjectives.
  std::map<std::pair<std::string, std::string>, std::vector<const Edge*>> attached;
  for (const auto& e : edges) {
    if (options_.antonymRelations.contains(e.rel)) {
      attached[{e.rel, constant(e.start)}].push_back(&e);
    }
  }
  std::vector<AntonymConflict> conflicts;
  std::map<std::string, std::set<std::string>> antonymsOf;  // constant -> antonym constants
  auto antonyms = [&](const Edge& e) -> const std::set<std::string>& {
    const auto key = constant(e.end);
    auto it = antonymsOf.find(key);
    if (it == antonymsOf.end()) {
      std::set<std::string> found;
      EdgeQuery q = EdgeQuery::relAny("/r/Antonym", e.end).withLimit(EdgeQuery::kNoLimit);
      q.normalised = options_.normalise;
      for (const auto& a : store_.query(q)) {
        const auto start = constant(a.start);
        found.insert(start == key ? constant(a.end) : start);
      }
      it = antonymsOf.emplace(key, std::move(found)).first;
    }
    return it->second;
  };
  for (auto& [key, group] : attached) {
    for (std::size_t i = 0; i < group.size(); ++i) {
      const auto& opposite = antonyms(*group[i]);
      for (std::size_t j = i + 1; j < group.size(); ++j) {
        if (!opposite.contains(constant(group[j]->end))) {
          continue;
        }
        const Edge* a = group[i];
        const Edge* b = group[j];
        if (weight(b->weight) > weight(a->weight) ||
            (weight(b->weight) == weight(a->weight) && b->uri < a->uri)) {
          std::swap(a, b);
        }
        conflicts.push_back({*a, *b, weight(a->weight) == weight(b->weight)});
      }
    }
  }
  return conflicts;
}

Translation AspTranslator::translate(const std::vector<Edge>& edges) {
  Translation t;
  t.conflicts = findConflicts(edges);
  // Edge URI -> how it is written: fact, external true, external false, or dropped.
  enum class Form { Fact, ExternalTrue, ExternalFalse, Dropped };
  std::map<std::string, Form> forms;
  for (const auto& c : t.conflicts) {
    if (options_.antonyms == AntonymMode::KeepHighestWeight && !c.tie) {
      forms[c.lighter.uri] = Form::Dropped;
    } else if (options_.antonyms == AntonymMode::Externals) {
      forms.try_emplace(c.heavier.uri, Form::ExternalTrue);
      if (!c.tie) {
        forms[c.lighter.uri] = Form::ExternalFalse;
      } else {
        forms.try_emplace(c.lighter.uri, Form::ExternalTrue);
      }
    }
  }
  // (predicate, start, end) -> (weight, form): one atom per triple, the highest weight.
  std::map<std::tuple<std::string, std::string, std::string>, std::pair<int, Form>> atoms;
  for (const auto& e : edges) {
    const auto it = forms.find(e.uri);
    const Form form = it == forms.end() ? Form::Fact : it->second;
    if (form == Form::Dropped) {
      ++t.dropped;
      continue;
    }
    const auto key =
        std::make_tuple(commonsensePredicate(e.rel), constant(e.start), constant(e.end));
    const int w = weight(e.weight);
    auto [slot, inserted] = atoms.try_emplace(key, w, form);
    if (!inserted && w > slot->second.first) {
      slot->second = {w, form};
    }
  }
  for (const auto& [key, value] : atoms) {
    const auto& [predicate, start, end] = key;
    const std::string atom =
        predicate + "(" + start + "," + end + "," + std::to_string(value.first) + ")";
    switch (value.second) {
      case Form::Fact:
        t.program += atom + ".\n";
        ++t.facts;
        break;
      case Form::ExternalTrue:
        t.program += "#external " + atom + ". [true]\n";
        ++t.externals;
        break;
      case Form::ExternalFalse:
        t.program += "#external " + atom + ". [false]\n";
        ++t.externals;
        break;
      case Form::Dropped:
        break;
    }
  }
  return t;
}

}  // namespace knowteam::commonsense
