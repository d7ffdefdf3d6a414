#pragma once

// The thesis's transport example (Figure 3.10): objects to clean up, some with a handle, each
// with a weight. Objects and handles are externals, so a test can change them.
#include <string>

#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::solvers::asp::testing {

inline constexpr const char* kTransportWorld = R"(
#external object(cup). #external object(box). #external object(vase). #external object(book).
#external hasHandle(cup). #external hasHandle(box). #external hasHandle(vase).
#external hasHandle(book).
weight(cup,2). weight(box,9). weight(vase,4). weight(book,1).
label(cup,"Blue cup"). label(box,"Crate").
)";

// cup, box, vase and book are objects; cup, box and vase have a handle (book has none).
inline void loadTransportWorld(kb::KnowledgeBase& kb) {
  kb.add("base", {}, kTransportWorld, "transport.lp");
  kb.ground("base");
  for (const char* o : {"cup", "box", "vase", "book"}) {
    kb.assignExternal(Clingo::Function("object", {Clingo::Id(o)}), Clingo::TruthValue::True);
  }
  for (const char* o : {"cup", "box", "vase"}) {
    kb.assignExternal(Clingo::Function("hasHandle", {Clingo::Id(o)}), Clingo::TruthValue::True);
  }
}

inline void setHandle(kb::KnowledgeBase& kb, const char* object, bool value) {
  kb.assignExternal(Clingo::Function("hasHandle", {Clingo::Id(object)}),
                    value ? Clingo::TruthValue::True : Clingo::TruthValue::False);
}

}  // namespace knowteam::solvers::asp::testing
