#include "PatternIndex.hpp"

#include <algorithm>

namespace knowteam::kb {

namespace {

bool isGround(const AtomPattern& p) {
  return std::all_of(p.args.begin(), p.args.end(), [](const auto& a) { return a.has_value(); });
}

Clingo::Symbol atomOf(const AtomPattern& p) {
  std::vector<Clingo::Symbol> args;
  args.reserve(p.args.size());
  for (const auto& a : p.args) {
    args.push_back(*a);
  }
  return Clingo::Function(p.name, {args.data(), args.size()});
}

AtomPattern patternOf(Clingo::Symbol atom) {
  AtomPattern p{atom.name(), {}};
  for (auto a : atom.arguments()) {
    p.args.emplace_back(a);
  }
  return p;
}

}  // namespace

std::size_t PatternIndex::KeyHash::operator()(const Key& k) const noexcept {
  return std::hash<const void*>{}(k.name) ^ (k.arity * 0x9e3779b97f4a7c15ULL);
}

void PatternIndex::add(const AtomPattern& read) {
  auto& reads = byPredicate_[Key{read.name, read.args.size()}];
  if (reads.any) {
    return;
  }
  if (isGround(read)) {
    reads.ground.insert(atomOf(read));
    return;
  }
  const bool open =
      std::none_of(read.args.begin(), read.args.end(), [](const auto& a) { return a.has_value(); });
  if (open || reads.partial.size() >= kMaxPartial) {
    reads = Reads{};
    reads.any = true;
    return;
  }
  const auto same = [&](const AtomPattern& p) { return p.args == read.args; };
  if (std::none_of(reads.partial.begin(), reads.partial.end(), same)) {
    reads.partial.push_back(read);
  }
}

bool PatternIndex::mayMatch(const AtomPattern& defined) const {
  if (opaque_) {
    return true;
  }
  const auto it = byPredicate_.find(Key{defined.name, defined.args.size()});
  if (it == byPredicate_.end()) {
    return false;
  }
  const auto& reads = it->second;
  if (reads.any) {
    return true;
  }
  const auto matches = [&](const AtomPattern& p) { return p.mayMatch(defined); };
  if (std::any_of(reads.partial.begin(), reads.partial.end(), matches)) {
    return true;
  }
  if (isGround(defined)) {
    return reads.ground.contains(atomOf(defined));
  }
  return std::any_of(reads.ground.begin(), reads.ground.end(),
                     [&](Clingo::Symbol atom) { return patternOf(atom).mayMatch(defined); });
}

void PatternIndex::clear() {
  byPredicate_.clear();
  opaque_ = false;
}

}  // namespace knowteam::kb
