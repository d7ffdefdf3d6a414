#include "knowteam/commonsense/CommonsenseKnowledge.hpp"

#include <sstream>

#include "knowteam/commonsense/AspName.hpp"
#include "knowteam/commonsense/ConceptUri.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::commonsense {

CommonsenseKnowledge::CommonsenseKnowledge(kb::KnowledgeBase& kb, ConceptStore& store,
                                           TranslationOptions options,
                                           std::set<std::string> situationalRelations)
    : kb_(kb), store_(store), translator_(store, std::move(options)) {
  for (const auto& r : situationalRelations) {
    relations_.insert(relationUri(r));
  }
}

Clingo::Symbol CommonsenseKnowledge::term(const std::string& text) const {
  try {
    return Clingo::parse_term(text.c_str());
  } catch (const std::exception& e) {
    throw InputError("'" + text + "' is not an ASP term: " + e.what());
  }
}

Translation CommonsenseKnowledge::addCommonsense(const EdgeQuery& query) {
  return addCommonsense(store_.query(query));
}

Translation CommonsenseKnowledge::addCommonsense(const std::vector<Edge>& edges) {
  auto t = translator_.translate(edges);
  // Only lines not added before: a fact defined twice in two steps would break the module
  // property.
  std::string fresh;
  std::istringstream lines(t.program);
  for (std::string line; std::getline(lines, line);) {
    if (factsAdded_.insert(line).second) {
      fresh += line + "\n";
    }
  }
  if (!fresh.empty()) {
    // clingo grounds every statement of a section again when the section is grounded again,
    // which would reset the truth values of externals; so each batch has its own section.
    const auto section = commonsenseBatches_ == 0
                             ? std::string("commonsenseKnowledge")
                             : "commonsenseKnowledge_" + std::to_string(commonsenseBatches_);
    kb_.add(section, {}, fresh, "<conceptnet>");
    kb_.ground(section);
    ++commonsenseBatches_;
  }
  return t;
}

void CommonsenseKnowledge::observe(const std::string& object, const std::string& type, bool holds) {
  const auto o = term(object);
  const auto t = Clingo::Id(translator_.constant(conceptUri(type)).c_str());
  const auto atom = Clingo::Function("is", {o, t});
  if (observed_.insert(atom.to_string()).second) {
    // One parameterised section grounded per observation: grounding it again for another
    // object does not declare (and so reset) the earlier externals again.
    if (observed_.size() == 1) {
      kb_.add("sensorKnowledge", {"o", "t"}, "#external is(o,t).", "<sensor>");
    }
    kb_.ground("sensorKnowledge", {o, t});
    // clingo instantiates a rule with the atoms known when it is grounded, so the lessons are
    // grounded again (each in a section of its own) to cover the new object too.
    for (const auto& [rules, origin] : lessons_) {
      groundLesson(rules, origin);
    }
  }
  kb_.assignExternal(atom, holds ? Clingo::TruthValue::True : Clingo::TruthValue::False);
}

std::string CommonsenseKnowledge::situationalProgram() const {
  std::string program;
  for (const auto& rel : relations_) {
    const auto p = situationalPredicate(rel);
    program += "#external -" + p + "(n,m).\n";
    program += p + "(n,m,W) :- not -" + p + "(n,m), is(n,T1), is(m,T2), " +
               commonsensePredicate(rel) + "(T1,T2,W).\n";
  }
  return program;
}

void CommonsenseKnowledge::relate(const std::string& n, const std::string& m) {
  const auto a = term(n);
  const auto b = term(m);
  if (!related_.insert({a.to_string(), b.to_string()}).second) {
    return;
  }
  if (!situationalAdded_) {
    kb_.add("situationalKnowledge", {"n", "m"}, situationalProgram(), "<situational>");
    situationalAdded_ = true;
  }
  kb_.ground("situationalKnowledge", {a, b});
}

void CommonsenseKnowledge::exception(const std::string& rel, const std::string& n,
                                     const std::string& m, bool holds) {
  const auto a = term(n);
  const auto b = term(m);
  if (!related_.contains({a.to_string(), b.to_string()})) {
    throw StateError("relate(" + n + ", " + m +
                     ") first: the exception is an external of that pair");
  }
  const auto atom = Clingo::Function(situationalPredicate(relationUri(rel)).c_str(), {a, b}, false);
  kb_.assignExternal(atom, holds ? Clingo::TruthValue::True : Clingo::TruthValue::False);
}

void CommonsenseKnowledge::groundLesson(const std::string& rules, const std::string& origin) {
  // Each grounding gets its own section, so grounding it never grounds another lesson again.
  const auto section = "humanKnowledge" + std::to_string(humanSections_);
  kb_.add(section, {}, rules, origin);
  kb_.ground(section);
  ++humanSections_;
}

void CommonsenseKnowledge::teachException(const std::string& rules, const std::string& origin) {
  groundLesson(rules, origin);
  lessons_.emplace_back(rules, origin);
}

}  // namespace knowteam::commonsense
