#pragma once

#include <clingo.hh>

#include <cstddef>
#include <span>
#include <unordered_map>
#include <vector>

namespace knowteam::kb {

// A predicate as a filter sees it: name, arity and classical sign (`p/1` and `-p/1` differ).
struct Signature {
  char const* name = "";  // interned by clingo: equal names have equal pointers
  std::size_t arity = 0;
  bool positive = true;

  static Signature of(Clingo::Symbol atom);
  friend bool operator==(const Signature& a, const Signature& b) {
    return a.name == b.name && a.arity == b.arity && a.positive == b.positive;
  }
};

struct SignatureHash {
  std::size_t operator()(const Signature& s) const noexcept;
};

// The atoms of one model grouped by signature, so a query for one predicate costs in proportion
// to that predicate's atoms and not to the model's size.
class IndexedModel {
 public:
  IndexedModel() = default;
  explicit IndexedModel(std::vector<Clingo::Symbol> symbols);

  const std::vector<Clingo::Symbol>& symbols() const { return symbols_; }
  // Atoms with this signature, in model order; empty if there are none.
  std::span<const Clingo::Symbol> withSignature(const Signature& signature) const;
  bool contains(Clingo::Symbol atom) const;

 private:
  std::vector<Clingo::Symbol> symbols_;
  // Positions into symbols_ per signature, kept contiguous by sorting a copy.
  std::vector<Clingo::Symbol> bySignature_;
  std::unordered_map<Signature, std::pair<std::size_t, std::size_t>, SignatureHash> ranges_;
};

}  // namespace knowteam::kb
