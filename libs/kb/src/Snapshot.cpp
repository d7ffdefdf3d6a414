#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::kb {

const std::vector<IndexedModel>& Snapshot::models() const {
  std::call_once(indexed_, [this] {
    models_.reserve(result_.models.size());
    for (const auto& m : result_.models) {
      models_.emplace_back(m.symbols);
    }
  });
  return models_;
}

std::vector<std::vector<Clingo::Symbol>> Snapshot::extensionAtoms(QueryId id) const {
  const auto it = extensionAtoms_.find(id);
  return it == extensionAtoms_.end() ? std::vector<std::vector<Clingo::Symbol>>{} : it->second;
}

}  // namespace knowteam::kb
