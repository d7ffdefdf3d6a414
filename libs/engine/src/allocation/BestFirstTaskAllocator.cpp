#include <algorithm>
#include <cstdint>
#include <queue>

#include "knowteam/engine/allocation/TaskAllocator.hpp"

namespace knowteam::engine {

std::vector<AgentId> Allocation::agentsOn(const model::EntryPoint* ep) const {
  std::vector<AgentId> out;
  for (const auto& [agent, e] : assignment) {
    if (e == ep) {
      out.push_back(agent);
    }
  }
  return out;
}

namespace {

bool usable(const model::EntryPoint& ep) {
  return ep.task != nullptr && ep.state != nullptr && ep.maxCardinality > 0;
}

bool mayTake(const AgentInContext& a, const model::EntryPoint& ep) {
  return a.mayWork && usable(ep) && (a.role == nullptr || a.role->allows(ep.task));
}

double contribution(const AllocationRequest& r, const model::Plan& plan,
                    const model::EntryPoint& ep, const AgentInContext& a) {
  double u = r.priorityWeight * (a.role != nullptr ? a.role->priority(ep.task) : 0.5);
  if (r.domainUtility) {
    u += r.domainUtility(plan, ep, a);
  }
  if (a.currentPlan == &plan && a.currentEntryPoint == &ep) {
    u += r.similarityWeight;
  }
  return u;
}

std::vector<int> successesPerEntryPoint(const AllocationRequest& r, const model::Plan& plan) {
  std::vector<int> out(plan.entryPoints.size(), 0);
  const auto it = r.succeeded.find(&plan);
  if (it != r.succeeded.end()) {
    for (const auto* ep : it->second) {
      for (std::size_t e = 0; e < plan.entryPoints.size(); ++e) {
        if (&plan.entryPoints[e] == ep) {
          ++out[e];
        }
      }
    }
  }
  return out;
}

// One candidate plan: the search.
class Search {
 public:
  Search(const AllocationRequest& r, const model::Plan& plan) : r_(r), plan_(plan) {
    n_ = r.agents.size();
    m_ = plan.entryPoints.size();
    successes_ = successesPerEntryPoint(r, plan);
    options_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      for (std::size_t e = 0; e < m_; ++e) {
        if (mayTake(r.agents[i], plan.entryPoints[e])) {
          options_[i].push_back({static_cast<int>(e),
                                 contribution(r, plan, plan.entryPoints[e], r.agents[i])});
        }
      }
      // Better first; ties in model order. Idle (-1, 0.0) comes last, and only for an agent
      // that may take some entry point (idle: they are full); one that may take none cannot be
      // part of this plan, and no assignment is valid.
      std::stable_sort(options_[i].begin(), options_[i].end(),
                       [](const Option& a, const Option& b) { return a.value > b.value; });
      if (!options_[i].empty()) {
        options_[i].push_back({-1, 0.0});
      }
    }
    // Symmetry: the previous agent with the same options, role and place.
    previousTwin_.assign(n_, -1);
    for (std::size_t i = 0; i < n_; ++i) {
      for (std::size_t j = i; j-- > 0;) {
        const auto& a = r.agents[i];
        const auto& b = r.agents[j];
        if (a.role == b.role && a.mayWork == b.mayWork && a.currentPlan == b.currentPlan &&
            a.currentEntryPoint == b.currentEntryPoint && sameOptions(options_[i], options_[j])) {
          previousTwin_[i] = static_cast<int>(j);
          break;
        }
      }
    }
  }

  std::optional<Allocation> run() {
    Node root;
    root.counts.assign(m_, 0);
    root.bound = bound(root);
    if (!feasible(root)) {
      return std::nullopt;
    }
    push(std::move(root));
    std::size_t expanded = 0;
    while (!queue_.empty() && expanded < r_.nodeBudget) {
      const std::size_t index = queue_.top().index;
      queue_.pop();
      ++expanded;
      const Node node = nodes_[index];  // copy: nodes_ grows below
      if (node.depth == n_) {
        auto assignment = assignmentOf(index);
        if (isValidAssignment(r_, plan_, assignment) && expandable(assignment)) {
          return finish(assignment, node.value, expanded);
        }
        continue;
      }
      const std::size_t i = node.depth;
      const int twinChoice = previousTwin_[i] >= 0 ? choiceOf(index, previousTwin_[i]) : -2;
      for (std::size_t k = 0; k < options_[i].size(); ++k) {
        const Option& o = options_[i][k];
        if (twinChoice != -2 && static_cast<int>(k) < twinChoice) {
          continue;  // canonical order among identical agents
        }
        if (o.entryPoint >= 0) {
          const auto e = static_cast<std::size_t>(o.entryPoint);
          if (node.counts[e] >= plan_.entryPoints[e].maxCardinality) {
            continue;
          }
        }
        Node child;
        child.parent = static_cast<std::int64_t>(index);
        child.depth = i + 1;
        child.choice = static_cast<int>(k);
        child.counts = node.counts;
        if (o.entryPoint >= 0) {
          ++child.counts[static_cast<std::size_t>(o.entryPoint)];
        }
        child.value = node.value + o.value;
        if (!feasible(child)) {
          continue;
        }
        child.bound = child.value + bound(child);
        push(std::move(child));
      }
    }
    return std::nullopt;
  }

 private:
  struct Option {
    int entryPoint;  // index into plan.entryPoints; -1: idle
    double value;
  };
  struct Node {
    std::int64_t parent = -1;
    std::size_t depth = 0;
    int choice = -1;  // index into options_[depth - 1]
    std::vector<int> counts;
    double value = 0.0;
    double bound = 0.0;
  };
  struct QueueEntry {
    double bound;
    std::size_t depth;
    std::size_t index;
    bool operator<(const QueueEntry& o) const {  // "lower priority than"
      if (bound != o.bound) {
        return bound < o.bound;
      }
      if (depth != o.depth) {
        return depth < o.depth;
      }
      return index > o.index;
    }
  };

  static bool sameOptions(const std::vector<Option>& a, const std::vector<Option>& b) {
    if (a.size() != b.size()) {
      return false;
    }
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (a[k].entryPoint != b[k].entryPoint || a[k].value != b[k].value) {
        return false;
      }
    }
    return true;
  }

  void push(Node node) {
    const double b = node.bound;
    const std::size_t d = node.depth;
    nodes_.push_back(std::move(node));
    queue_.push({b, d, nodes_.size() - 1});
  }

  // The best each unassigned agent can still add, on an entry point with room.
  double bound(const Node& node) const {
    double sum = 0.0;
    for (std::size_t i = node.depth; i < n_; ++i) {
      for (const auto& o : options_[i]) {
        if (o.entryPoint < 0 ||
            node.counts[static_cast<std::size_t>(o.entryPoint)] <
                plan_.entryPoints[static_cast<std::size_t>(o.entryPoint)].maxCardinality) {
          sum += std::max(o.value, 0.0);
          break;
        }
      }
    }
    return sum;
  }

  // Enough agents left to reach every minimum cardinality.
  bool feasible(const Node& node) const {
    int missing = 0;
    for (std::size_t e = 0; e < m_; ++e) {
      missing += std::max(0, plan_.entryPoints[e].minCardinality - node.counts[e] - successes_[e]);
    }
    return missing <= static_cast<int>(n_ - node.depth);
  }

  int choiceOf(std::size_t index, int agent) const {
    std::int64_t at = static_cast<std::int64_t>(index);
    while (at >= 0) {
      const Node& n = nodes_[static_cast<std::size_t>(at)];
      if (static_cast<int>(n.depth) - 1 == agent) {
        return n.choice;
      }
      at = n.parent;
    }
    return -2;
  }

  std::vector<const model::EntryPoint*> assignmentOf(std::size_t index) const {
    std::vector<const model::EntryPoint*> out(n_, nullptr);
    std::int64_t at = static_cast<std::int64_t>(index);
    while (at >= 0) {
      const Node& n = nodes_[static_cast<std::size_t>(at)];
      if (n.depth > 0) {
        const auto& o = options_[n.depth - 1][static_cast<std::size_t>(n.choice)];
        out[n.depth - 1] =
            o.entryPoint < 0 ? nullptr : &plan_.entryPoints[static_cast<std::size_t>(o.entryPoint)];
      }
      at = n.parent;
    }
    return out;
  }

  bool expandable(const std::vector<const model::EntryPoint*>& assignment) const {
    if (!r_.expandable) {
      return true;
    }
    for (const auto& ep : plan_.entryPoints) {
      std::vector<AgentId> agents;
      for (std::size_t i = 0; i < n_; ++i) {
        if (assignment[i] == &ep) {
          agents.push_back(r_.agents[i].id);
        }
      }
      if (!agents.empty() && !r_.expandable(plan_, ep, agents)) {
        return false;
      }
    }
    return true;
  }

  Allocation finish(const std::vector<const model::EntryPoint*>& assignment, double value,
                    std::size_t expanded) const {
    Allocation a;
    a.plan = &plan_;
    a.utility = value;
    a.nodes = expanded;
    for (std::size_t i = 0; i < n_; ++i) {
      a.assignment.emplace_back(r_.agents[i].id, assignment[i]);
      if (r_.agents[i].id == r_.self) {
        a.entryPoint = assignment[i];
      }
    }
    return a;
  }

  const AllocationRequest& r_;
  const model::Plan& plan_;
  std::size_t n_ = 0;
  std::size_t m_ = 0;
  std::vector<int> successes_;
  std::vector<std::vector<Option>> options_;
  std::vector<int> previousTwin_;
  std::vector<Node> nodes_;
  std::priority_queue<QueueEntry> queue_;
};

}  // namespace

bool isValidAssignment(const AllocationRequest& r, const model::Plan& plan,
                       const std::vector<const model::EntryPoint*>& assignment) {
  if (assignment.size() != r.agents.size()) {
    return false;
  }
  const auto successes = successesPerEntryPoint(r, plan);
  std::vector<int> counts(plan.entryPoints.size(), 0);
  for (std::size_t i = 0; i < assignment.size(); ++i) {
    const auto* ep = assignment[i];
    if (ep == nullptr) {
      continue;
    }
    const auto e = static_cast<std::size_t>(ep - plan.entryPoints.data());
    if (e >= plan.entryPoints.size() || !mayTake(r.agents[i], *ep)) {
      return false;
    }
    ++counts[e];
  }
  for (std::size_t e = 0; e < plan.entryPoints.size(); ++e) {
    const auto& ep = plan.entryPoints[e];
    if (counts[e] > ep.maxCardinality || counts[e] + successes[e] < ep.minCardinality) {
      return false;
    }
  }
  for (std::size_t i = 0; i < assignment.size(); ++i) {
    if (assignment[i] != nullptr) {
      continue;
    }
    bool mayTakeAny = false;
    for (std::size_t e = 0; e < plan.entryPoints.size(); ++e) {
      if (mayTake(r.agents[i], plan.entryPoints[e])) {
        mayTakeAny = true;
        if (counts[e] < plan.entryPoints[e].maxCardinality) {
          return false;  // idles although it could work
        }
      }
    }
    if (!mayTakeAny) {
      return false;  // can be no part of this plan
    }
  }
  return true;
}

double assignmentUtility(const AllocationRequest& r, const model::Plan& plan,
                         const std::vector<const model::EntryPoint*>& assignment) {
  double u = 0.0;
  for (std::size_t i = 0; i < assignment.size() && i < r.agents.size(); ++i) {
    if (assignment[i] != nullptr) {
      u += contribution(r, plan, *assignment[i], r.agents[i]);
    }
  }
  return u;
}

std::optional<Allocation> BestFirstTaskAllocator::allocate(const AllocationRequest& request) {
  std::optional<Allocation> best;
  std::size_t nodes = 0;
  // Candidates that did not fail here first; the failed ones only when none of those works.
  for (const bool failedOnes : {false, true}) {
    for (const auto* plan : request.candidates) {
      if (plan == nullptr) {
        continue;
      }
      const auto f = request.failures.find(plan->id);
      const bool failed = f != request.failures.end() && f->second > 0;
      if (failed != failedOnes || (request.conditionsHold && !request.conditionsHold(*plan))) {
        continue;
      }
      auto a = Search(request, *plan).run();
      if (a) {
        nodes += a->nodes;
        if (!best || a->utility > best->utility) {
          best = std::move(a);
        }
      }
    }
    if (best) {
      best->nodes = nodes;
      return best;
    }
  }
  return std::nullopt;
}

}  // namespace knowteam::engine
