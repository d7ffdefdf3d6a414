#pragma once

#include <clingo.hh>
#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "knowteam/worldmodel/Node.hpp"

// Declarative mappings from a buffer to knowledge (docs/formats/world-model.md):
//  - external: the newest valid entry of each key makes an atom true as a knowledge-base external
//    the agent's programs declare; when that entry expires, or a newer entry of the key makes
//    another atom, the old atom is set false;
//  - facts: the same, as retractable facts the world model declares itself
//  (KnowledgeSink::setFact);
//  - blackboard: the newest valid value under a blackboard key, erased when it expires.
// Each runs on new input and also wakes itself when the entry it relies on expires
// (NodeContext::wakeAt), so expiry needs no polling rate and no new input.
namespace knowteam::worldmodel {

// A term with placeholders for fields of a JSON value: "seen({cup},{colour},{x},{y})". A
// placeholder stands for a whole term (not part of a name or a string); `{pose.x}` reads a nested
// field. Values become terms by toSymbol().
class AtomTemplate {
 public:
  // InputError for a malformed placeholder, text that is no ground term, or a term that is no
  // atom (a number, a string, a tuple).
  static AtomTemplate parse(std::string_view text);

  // InputError naming the field when it is missing or has no term (toSymbol).
  Clingo::Symbol instantiate(const nlohmann::json& value) const;
  const std::string& text() const { return text_; }
  const std::vector<std::string>& fields() const { return fields_; }

 private:
  std::string text_;
  Clingo::Symbol pattern_;
  std::vector<std::string> fields_;
  std::vector<Clingo::Symbol> placeholders_;
};

// A JSON value as a clingo term: strings that are lower-case identifiers (red, c1, _x) become
// constants, other strings quoted strings; whole numbers numbers (clingo's are 32-bit integers);
// true and false the constants true and false. Fractions, null, arrays and objects: InputError
// naming `field`.
Clingo::Symbol toSymbol(const nlohmann::json& value, std::string_view field);

// The field at a dotted path ("pose.x") of a JSON object; nullptr when absent.
const nlohmann::json* fieldOf(const nlohmann::json& value, std::string_view path);

enum class KnowledgeTarget {
  External,  // KnowledgeSink::setExternal: declared by the agent's programs
  Fact,      // KnowledgeSink::setFact: declared by the world model
};

namespace detail {
// The atoms a keyed mapping holds true and what they should be after this run.
class HeldAtoms {
 public:
  void want(Clingo::Symbol atom, TimePoint time);
  void fail(std::string error);
  // Sets what changed, asks to wake up when the oldest chosen entry expires, then throws an
  // InputError for the first entry that could not be mapped.
  void apply(NodeContext& context, KnowledgeTarget target, Duration maxAge);

 private:
  std::set<Clingo::Symbol> held_;
  std::set<Clingo::Symbol> wanted_;
  std::optional<TimePoint> oldestChosen_;
  std::string firstError_;
};

// What a blackboard mapping wrote under its key.
class BoardValue {
 public:
  void apply(NodeContext& context, const std::string& key,
             std::optional<std::pair<TimePoint, nlohmann::json>> newest, Duration maxAge);

 private:
  std::optional<std::pair<TimePoint, nlohmann::json>> written_;
};
}  // namespace detail

// The keyed mapping of a buffer of T to knowledge: for each distinct key, the atom of its newest
// valid entry holds. C++ code gives the key and atom functions; a function that throws makes that
// entry's key hold nothing this run (the run then fails with its message, counted and logged).
template <class T>
class AtomMapping final : public Node {
 public:
  using KeyOf = std::function<std::string(const T&)>;
  using AtomOf = std::function<Clingo::Symbol(const T&)>;

  // An empty `key` function: the whole buffer is one key (only the newest valid entry counts).
  AtomMapping(std::string buffer, KnowledgeTarget target, KeyOf key, AtomOf atom)
      : buffer_(std::move(buffer)), target_(target), key_(std::move(key)), atom_(std::move(atom)) {}

  void run(NodeContext& context) override {
    const auto& buffer = context.input<T>(buffer_);
    std::set<std::string> keys;
    for (const auto& entry : buffer.validEntries(context.now())) {
      try {
        if (!keys.insert(key_ ? key_(entry.value) : std::string()).second) {
          continue;  // an older entry of a key already decided
        }
        held_.want(atom_(entry.value), entry.time);
      } catch (const std::exception& e) {
        held_.fail(e.what());
      }
    }
    held_.apply(context, target_, buffer.maxAge());
  }

 private:
  std::string buffer_;
  KnowledgeTarget target_;
  KeyOf key_;
  AtomOf atom_;
  detail::HeldAtoms held_;
};

// The newest valid value of a buffer of T under a blackboard key; erased when it expires. The
// mapping owns the key: it overwrites what others put there.
template <class T>
class BlackboardMapping final : public Node {
 public:
  using ToJson = std::function<nlohmann::json(const T&)>;

  BlackboardMapping(
      std::string buffer, std::string key,
      ToJson toJson = [](const T& v) { return nlohmann::json(v); })
      : buffer_(std::move(buffer)), key_(std::move(key)), toJson_(std::move(toJson)) {}

  void run(NodeContext& context) override {
    const auto& buffer = context.input<T>(buffer_);
    const auto valid = buffer.validEntries(context.now());
    std::optional<std::pair<TimePoint, nlohmann::json>> newest;
    if (!valid.empty()) {
      newest.emplace(valid.front().time, toJson_(valid.front().value));
    }
    board_.apply(context, key_, std::move(newest), buffer.maxAge());
  }

 private:
  std::string buffer_;
  std::string key_;
  ToJson toJson_;
  detail::BoardValue board_;
};

// The mappings on JSON buffers, as configuration builds them. An empty keyField: one key.
std::unique_ptr<Node> externalMapping(std::string buffer, std::string keyField, AtomTemplate atom);
std::unique_ptr<Node> factMapping(std::string buffer, std::string keyField, AtomTemplate atom);
std::unique_ptr<Node> blackboardMapping(std::string buffer, std::string key);

}  // namespace knowteam::worldmodel
