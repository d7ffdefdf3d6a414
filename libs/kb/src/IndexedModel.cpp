#include "knowteam/kb/IndexedModel.hpp"

#include <algorithm>
#include <functional>

namespace knowteam::kb {

Signature Signature::of(Clingo::Symbol atom) {
  if (atom.type() != Clingo::SymbolType::Function) {
    return Signature{"", 0, true};  // numbers and strings are never atoms; they group together
  }
  return Signature{atom.name(), atom.arguments().size(), atom.is_positive()};
}

std::size_t SignatureHash::operator()(const Signature& s) const noexcept {
  const std::size_t h = std::hash<const void*>{}(s.name);
  return h ^ (s.arity * 0x9e3779b97f4a7c15ULL) ^ (s.positive ? 0 : 0x51ed270b27f2a3b1ULL);
}

IndexedModel::IndexedModel(std::vector<Clingo::Symbol> symbols) : symbols_(std::move(symbols)) {
  // Counting sort by signature: one pass to size the groups, one to fill them.
  std::unordered_map<Signature, std::size_t, SignatureHash> counts;
  for (auto s : symbols_) {
    ++counts[Signature::of(s)];
  }
  std::size_t offset = 0;
  ranges_.reserve(counts.size());
  for (const auto& [signature, count] : counts) {
    ranges_.emplace(signature, std::make_pair(offset, offset));
    offset += count;
  }
  bySignature_.resize(symbols_.size());
  for (auto s : symbols_) {
    auto& range = ranges_[Signature::of(s)];
    bySignature_[range.second++] = s;
  }
}

std::span<const Clingo::Symbol> IndexedModel::withSignature(const Signature& signature) const {
  const auto it = ranges_.find(signature);
  if (it == ranges_.end()) {
    return {};
  }
  return std::span<const Clingo::Symbol>(bySignature_.data() + it->second.first,
                                         it->second.second - it->second.first);
}

bool IndexedModel::contains(Clingo::Symbol atom) const {
  const auto group = withSignature(Signature::of(atom));
  return std::find(group.begin(), group.end(), atom) != group.end();
}

}  // namespace knowteam::kb
