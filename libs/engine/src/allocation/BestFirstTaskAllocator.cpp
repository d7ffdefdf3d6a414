#include <algorithm>
#include <cstdint>
#include <limits>
#include <queue>

#include "TransportRelaxation.hpp"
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

  Search(const AllocationRequest& r, const model::Plan& plan) : r_(r), plan_(plan) {
    n_ = r.agents.size();
    m_ = plan.entryPoints.size();
    successes_ = successesPerEntryPoint(r, plan);
    std::vector<std::vector<Option>> byAgent(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      for (std::size_t e = 0; e < m_; ++e) {
        if (mayTake(r.agents[i], plan.entryPoints[e])) {
          byAgent[i].push_back(
              {static_cast<int>(e), contribution(r, plan, plan.entryPoints[e], r.agents[i])});
        }
      }
      // Better first; ties in model order. Idle (-1, 0.0) comes last, and only for an agent
      // that may take some entry point (idle: they are full); one that may take none cannot be
      // part of this plan, and no assignment is valid.
      std::stable_sort(byAgent[i].begin(), byAgent[i].end(),
                       [](const Option& a, const Option& b) { return a.value > b.value; });
      if (!byAgent[i].empty()) {
        byAgent[i].push_back({-1, 0.0});
      }
    }
    // Identical agents (same role, place and options) are searched one after the other, and in
    // canonical order only: each takes an option no better than the one before it took.
    std::vector<std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < n_; ++i) {
      bool placed = false;
      for (auto& g : groups) {
        const auto& a = r.agents[i];
        const auto& b = r.agents[g.front()];
        if (a.role == b.role && a.mayWork == b.mayWork && a.currentPlan == b.currentPlan &&
            a.currentEntryPoint == b.currentEntryPoint &&
            sameOptions(byAgent[i], byAgent[g.front()])) {
          g.push_back(i);
          placed = true;
          break;
        }
      }
      if (!placed) {
        groups.push_back({i});
      }
    }
    groups_ = groups;
    byAgent_ = byAgent;
    for (const auto& g : groups) {
      for (std::size_t k = 0; k < g.size(); ++k) {
        order_.push_back(g[k]);
        options_.push_back(byAgent[g[k]]);
        twinBefore_.push_back(k > 0);
      }
    }
  }

  // Best-first within the node budget; when the budget runs out first (large teams with tight
  // cardinalities), a depth-first dive along the best bounds gives a valid, not necessarily
  // optimal, allocation, so a solvable problem is never reported unsolvable. Both are
  // deterministic.
  std::optional<Allocation> run() {
    // The root's interval: its upper end is the exact optimum of the transportation relaxation.
    // When that optimum is a valid allocation whose entry points expand, it is the answer.
    if (r_.relaxFirst) {
      TransportProblem tp;
      for (std::size_t e = 0; e < m_; ++e) {
        tp.minimum.push_back(std::max(0, plan_.entryPoints[e].minCardinality - successes_[e]));
        tp.maximum.push_back(plan_.entryPoints[e].maxCardinality);
      }
      for (const auto& g : groups_) {
        tp.classSize.push_back(static_cast<int>(g.size()));
        std::vector<double> row(m_, std::numeric_limits<double>::quiet_NaN());
        for (const auto& o : byAgent_[g.front()]) {
          if (o.entryPoint >= 0) {
            row[static_cast<std::size_t>(o.entryPoint)] = o.value;
          }
        }
        tp.value.push_back(std::move(row));
      }
      const auto relaxed = solveTransport(tp);
      if (!relaxed.feasible) {
        return std::nullopt;  // the minimums cannot be met even without the other rules
      }
      std::vector<const model::EntryPoint*> assignment(n_, nullptr);
      for (std::size_t k = 0; k < groups_.size(); ++k) {
        auto counts = relaxed.count[k];
        std::size_t member = 0;
        for (const auto& o : byAgent_[groups_[k].front()]) {  // better entry points first
          if (o.entryPoint < 0) {
            continue;
          }
          auto& c = counts[static_cast<std::size_t>(o.entryPoint)];
          for (; c > 0 && member < groups_[k].size(); --c, ++member) {
            assignment[groups_[k][member]] =
                &plan_.entryPoints[static_cast<std::size_t>(o.entryPoint)];
          }
        }
      }
      if (isValidAssignment(r_, plan_, assignment) && expandable(assignment)) {
        return finish(assignment, assignmentUtility(r_, plan_, assignment), 1, true);
      }
    }
    Node root;
    root.counts.assign(m_, 0);
    root.bound = bound(root);
    if (root.bound == -std::numeric_limits<double>::infinity()) {
      return std::nullopt;
    }
    nodes_.push_back(root);
    queue_.push({root.bound, 0, 0});
    std::size_t expanded = 0;
    while (!queue_.empty() && expanded < r_.nodeBudget) {
      const std::size_t index = queue_.top().index;
      queue_.pop();
      ++expanded;
      if (nodes_[index].depth == n_) {
        if (auto a = accept(index, expanded, true)) {
          return a;
        }
        continue;
      }
      for (auto& child : children(index)) {
        push(std::move(child));
      }
    }
    if (queue_.empty()) {
      return std::nullopt;  // searched everything: nothing valid
    }
    return dive(expanded);
  }

 private:
  std::vector<Node> children(std::size_t index) const {
    std::vector<Node> out;
    const Node& node = nodes_[index];
    const std::size_t i = node.depth;
    const int twinChoice = twinBefore_[i] ? node.choice : -2;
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
      const double rest = bound(child);
      if (rest == -std::numeric_limits<double>::infinity()) {
        continue;
      }
      child.bound = child.value + rest;
      out.push_back(std::move(child));
    }
    return out;
  }

  // A complete node's allocation, when it is valid and its entry points expand.
  std::optional<Allocation> accept(std::size_t index, std::size_t expanded, bool optimal) const {
    const auto assignment = assignmentOf(index);
    if (isValidAssignment(r_, plan_, assignment) && expandable(assignment)) {
      return finish(assignment, nodes_[index].value, expanded, optimal);
    }
    return std::nullopt;
  }

  std::optional<Allocation> dive(std::size_t expanded) {
    std::vector<std::size_t> stack{0};
    const std::size_t budget = r_.nodeBudget;
    for (std::size_t steps = 0; !stack.empty() && steps < budget; ++steps) {
      const std::size_t index = stack.back();
      stack.pop_back();
      ++expanded;
      if (nodes_[index].depth == n_) {
        if (auto a = accept(index, expanded, false)) {
          return a;
        }
        continue;
      }
      auto next = children(index);
      std::stable_sort(next.begin(), next.end(),
                       [](const Node& a, const Node& b) { return a.bound < b.bound; });
      for (auto& child : next) {  // the best ends on top
        nodes_.push_back(std::move(child));
        stack.push_back(nodes_.size() - 1);
      }
    }
    return std::nullopt;
  }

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

  // The interval's upper end: the best each unassigned agent can still add on an entry point
  // with room, less what the cardinalities must cost at least. Too many agents whose best is the
  // same entry point: the surplus moves, each losing at least the gap to its next best. Entry
  // points below their minimum: that many agents go there, each losing at least the gap from
  // its best to its best such entry point. Either loss alone is a valid deduction, so the larger
  // one is taken. Returns -infinity when the minimums cannot be met.
  double bound(const Node& node) const {
    const auto room = [&](int e) {
      return e < 0 || node.counts[static_cast<std::size_t>(e)] <
                          plan_.entryPoints[static_cast<std::size_t>(e)].maxCardinality;
    };
    std::vector<int> deficit(m_, 0);
    int missing = 0;
    for (std::size_t e = 0; e < m_; ++e) {
      deficit[e] =
          std::max(0, plan_.entryPoints[e].minCardinality - node.counts[e] - successes_[e]);
      missing += deficit[e];
    }
    double sum = 0.0;
    std::vector<std::vector<double>> surplusLoss(m_);
    std::vector<double> regrets;
    for (std::size_t i = node.depth; i < n_; ++i) {
      double best = 0.0;
      double second = 0.0;
      int bestEntry = -1;
      bool found = false;
      bool foundSecond = false;
      double bestDeficit = 0.0;
      bool mayFillDeficit = false;
      for (const auto& o : options_[i]) {
        if (!room(o.entryPoint)) {
          continue;
        }
        const double v = std::max(o.value, 0.0);
        if (!found) {
          best = v;
          bestEntry = o.entryPoint;
          found = true;
        } else if (!foundSecond) {
          second = v;
          foundSecond = true;
        }
        if (o.entryPoint >= 0 && deficit[static_cast<std::size_t>(o.entryPoint)] > 0 &&
            !mayFillDeficit) {
          bestDeficit = v;
          mayFillDeficit = true;
        }
      }
      sum += best;
      if (bestEntry >= 0) {
        surplusLoss[static_cast<std::size_t>(bestEntry)].push_back(best - second);
      }
      if (mayFillDeficit) {
        regrets.push_back(best - bestDeficit);
      }
    }
    if (static_cast<int>(regrets.size()) < missing) {
      return -std::numeric_limits<double>::infinity();
    }
    double surplus = 0.0;
    for (std::size_t e = 0; e < m_; ++e) {
      auto& losses = surplusLoss[e];
      const int roomLeft = plan_.entryPoints[e].maxCardinality - node.counts[e];
      const int over = static_cast<int>(losses.size()) - roomLeft;
      if (over > 0) {
        std::nth_element(losses.begin(), losses.begin() + (over - 1), losses.end());
        std::sort(losses.begin(), losses.begin() + over);
        for (int k = 0; k < over; ++k) {
          surplus += losses[static_cast<std::size_t>(k)];
        }
      }
    }
    double shortfall = 0.0;
    if (missing > 0) {
      std::partial_sort(regrets.begin(), regrets.begin() + missing, regrets.end());
      for (int k = 0; k < missing; ++k) {
        shortfall += regrets[static_cast<std::size_t>(k)];
      }
    }
    return sum - std::max(surplus, shortfall);
  }

  std::vector<const model::EntryPoint*> assignmentOf(std::size_t index) const {
    std::vector<const model::EntryPoint*> out(n_, nullptr);
    std::int64_t at = static_cast<std::int64_t>(index);
    while (at >= 0) {
      const Node& n = nodes_[static_cast<std::size_t>(at)];
      if (n.depth > 0) {
        const auto& o = options_[n.depth - 1][static_cast<std::size_t>(n.choice)];
        out[order_[n.depth - 1]] =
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
                    std::size_t expanded, bool optimal) const {
    Allocation a;
    a.optimal = optimal;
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
  std::vector<std::vector<Option>> byAgent_;      // by index into the request's agents
  std::vector<std::vector<std::size_t>> groups_;  // identical agents, in id order
  std::vector<std::size_t> order_;  // search position -> index into the request's agents
  std::vector<bool> twinBefore_;    // the agent before in the search is identical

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
  bool optimal = true;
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
        optimal = optimal && a->optimal;
        if (!best || a->utility > best->utility) {
          best = std::move(a);
        }
      }
    }
    if (best) {
      best->nodes = nodes;
      best->optimal = optimal;
      return best;
    }
  }
  return std::nullopt;
}

}  // namespace knowteam::engine
