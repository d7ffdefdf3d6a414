// The best-first team task allocation against brute force on random small instances (property
// test on a fixed list of seeds), and its determinism.
#include <gtest/gtest.h>

#include <deque>
#include <functional>
#include <random>

#include "knowteam/engine/allocation/TaskAllocator.hpp"

namespace knowteam::engine {
namespace {

// A random instance: a plan with up to 4 entry points, each of whose initial states holds a
// sub-plan with 2 entry points (nested plans), roles with random priorities (some tasks
// forbidden), cardinalities, successes, current positions and domain summands.
struct Instance {
  std::deque<model::Task> tasks;
  model::RoleSet roleSet;
  std::deque<model::State> states;
  std::deque<model::Plan> plans;  // [0]: the plan; then one sub-plan per entry point
  std::vector<AgentInContext> agents;
  std::map<std::pair<int, int>, double> domain;  // (agent index, entry point id) -> summand
  std::map<const model::Plan*, std::vector<const model::EntryPoint*>> succeeded;

  explicit Instance(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    const auto uniform = [&](int lo, int hi) {
      return std::uniform_int_distribution<int>(lo, hi)(rng);
    };
    const auto real = [&]() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng); };
    for (int t = 0; t < 6; ++t) {
      auto& task = tasks.emplace_back();
      task.id = 100 + t;
      task.name = "T" + std::to_string(t);
    }
    roleSet.defaultPriority = 0.5;
    const int roles = uniform(1, 3);
    roleSet.roles.resize(static_cast<std::size_t>(roles));
    for (int r = 0; r < roles; ++r) {
      auto& role = roleSet.roles[static_cast<std::size_t>(r)];
      role.id = 200 + r;
      role.roleSet = &roleSet;
      for (auto& task : tasks) {
        role.taskPriorities[&task] = real() < 0.1 ? -1.0 : std::round(real() * 4) / 4;
      }
    }
    long nextId = 1000;
    const auto makePlan = [&](int entryPoints, int taskOffset) -> model::Plan& {
      auto& plan = plans.emplace_back();
      plan.id = nextId++;
      plan.entryPoints.resize(static_cast<std::size_t>(entryPoints));
      for (int e = 0; e < entryPoints; ++e) {
        auto& ep = plan.entryPoints[static_cast<std::size_t>(e)];
        ep.id = nextId++;
        ep.task = &tasks[static_cast<std::size_t>((e + taskOffset) % 6)];
        ep.minCardinality = real() < 0.6 ? 0 : uniform(1, 2);
        ep.maxCardinality = std::max(1, ep.minCardinality + uniform(-1, 2));
        auto& state = states.emplace_back();
        state.id = nextId++;
        ep.state = &state;
        ep.plan = &plan;
      }
      return plan;
    };
    const int m = uniform(1, 4);
    auto& top = makePlan(m, 0);
    for (int e = 0; e < m; ++e) {
      makePlan(2, 4);
    }
    const int n = uniform(1, 6);
    for (int i = 0; i < n; ++i) {
      AgentInContext a;
      a.id = AgentId(static_cast<std::uint64_t>(10 + i));
      a.role = &roleSet.roles[static_cast<std::size_t>(uniform(0, roles - 1))];
      if (real() < 0.5) {
        a.currentPlan = &top;
        a.currentEntryPoint = &top.entryPoints[static_cast<std::size_t>(uniform(0, m - 1))];
      }
      agents.push_back(a);
      for (const auto& ep : top.entryPoints) {
        domain[{i, static_cast<int>(ep.id)}] = real() < 0.3 ? std::round(real() * 4) / 8 : 0.0;
      }
    }
    for (const auto& ep : top.entryPoints) {
      if (real() < 0.2) {
        succeeded[&top].push_back(&ep);
      }
    }
  }

  const model::Plan& top() const { return plans.front(); }
  const model::Plan& subPlanOf(const model::EntryPoint& ep) const {
    const auto index = static_cast<std::size_t>(&ep - top().entryPoints.data());
    return plans[1 + index];
  }

  AllocationRequest subRequest(const model::Plan& sub, const std::vector<AgentId>& ids) const {
    AllocationRequest r;
    r.candidates = {&sub};
    for (const auto id : ids) {
      for (const auto& a : agents) {
        if (a.id == id) {
          AgentInContext c = a;
          c.currentPlan = nullptr;
          c.currentEntryPoint = nullptr;
          r.agents.push_back(c);
        }
      }
    }
    r.self = ids.front();
    return r;
  }

  AllocationRequest request(TaskAllocator& sub) const {
    AllocationRequest r;
    r.candidates = {&top()};
    r.agents = agents;
    r.self = agents.front().id;
    r.succeeded = succeeded;
    r.domainUtility = [this](const model::Plan&, const model::EntryPoint& ep,
                             const AgentInContext& a) {
      for (std::size_t i = 0; i < agents.size(); ++i) {
        if (agents[i].id == a.id) {
          const auto it = domain.find({static_cast<int>(i), static_cast<int>(ep.id)});
          return it == domain.end() ? 0.0 : it->second;
        }
      }
      return 0.0;
    };
    r.expandable = [this, &sub](const model::Plan&, const model::EntryPoint& ep,
                                const std::vector<AgentId>& ids) {
      return sub.allocate(subRequest(subPlanOf(ep), ids)).has_value();
    };
    return r;
  }
};

// Every assignment of every agent to an entry point or to idling.
class BruteForce final : public TaskAllocator {
 public:
  std::optional<Allocation> allocate(const AllocationRequest& r) override {
    std::optional<Allocation> best;
    for (const auto* plan : r.candidates) {
      const std::size_t n = r.agents.size();
      const std::size_t m = plan->entryPoints.size();
      std::vector<std::size_t> digits(n, 0);  // m: idle
      while (true) {
        std::vector<const model::EntryPoint*> a(n);
        for (std::size_t i = 0; i < n; ++i) {
          a[i] = digits[i] == m ? nullptr : &plan->entryPoints[digits[i]];
        }
        if (isValidAssignment(r, *plan, a) && expandable(r, *plan, a)) {
          const double u = assignmentUtility(r, *plan, a);
          if (!best || u > best->utility + 1e-12) {
            best = Allocation{plan, nullptr, u, {}, 0};
            for (std::size_t i = 0; i < n; ++i) {
              best->assignment.emplace_back(r.agents[i].id, a[i]);
            }
          }
        }
        std::size_t k = 0;
        while (k < n && ++digits[k] > m) {
          digits[k++] = 0;
        }
        if (k == n) {
          break;
        }
      }
    }
    return best;
  }

 private:
  static bool expandable(const AllocationRequest& r, const model::Plan& plan,
                         const std::vector<const model::EntryPoint*>& a) {
    if (!r.expandable) {
      return true;
    }
    for (const auto& ep : plan.entryPoints) {
      std::vector<AgentId> ids;
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i] == &ep) {
          ids.push_back(r.agents[i].id);
        }
      }
      if (!ids.empty() && !r.expandable(plan, ep, ids)) {
        return false;
      }
    }
    return true;
  }
};

std::vector<const model::EntryPoint*> entryPoints(const Allocation& a) {
  std::vector<const model::EntryPoint*> out;
  for (const auto& [id, ep] : a.assignment) {
    out.push_back(ep);
  }
  return out;
}

class BestFirstAllocationModes : public ::testing::TestWithParam<bool> {};

// With the relaxation first (the default) and with the search alone.
TEST_P(BestFirstAllocationModes, IsOptimalAgainstBruteForceOnRandomNestedInstances) {
  int solvable = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const Instance instance(seed);
    BestFirstTaskAllocator bestFirst;
    BruteForce brute;
    auto mine = instance.request(bestFirst);
    mine.relaxFirst = GetParam();
    const auto ours = bestFirst.allocate(mine);
    const auto truth = brute.allocate(instance.request(brute));
    ASSERT_EQ(ours.has_value(), truth.has_value()) << "seed " << seed;
    if (!ours) {
      continue;
    }
    ++solvable;
    const auto request = instance.request(bestFirst);
    const auto assignment = entryPoints(*ours);
    EXPECT_TRUE(isValidAssignment(request, instance.top(), assignment)) << "seed " << seed;
    EXPECT_NEAR(ours->utility, truth->utility, 1e-9) << "seed " << seed;
    EXPECT_NEAR(ours->utility, assignmentUtility(request, instance.top(), assignment), 1e-9)
        << "seed " << seed;
  }
  // The seeds cover both outcomes.
  EXPECT_GT(solvable, 100);
  EXPECT_LT(solvable, 300);
}

INSTANTIATE_TEST_SUITE_P(RelaxationFirstOrSearchOnly, BestFirstAllocationModes, ::testing::Bool());

TEST(BestFirstAllocation, EveryAgentOfTheContextComputesTheSameAssignment) {
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const Instance instance(seed);
    BestFirstTaskAllocator allocator;
    std::optional<Allocation> first;
    for (const auto& agent : instance.agents) {
      auto request = instance.request(allocator);
      request.self = agent.id;
      const auto a = allocator.allocate(request);
      if (!first) {
        first = a;
        if (!a) {
          break;
        }
        continue;
      }
      ASSERT_TRUE(a.has_value()) << "seed " << seed;
      EXPECT_EQ(entryPoints(*a), entryPoints(*first)) << "seed " << seed;
      const auto mine = a->agentsOn(a->entryPoint);
      EXPECT_TRUE(a->entryPoint == nullptr ||
                  std::find(mine.begin(), mine.end(), agent.id) != mine.end());
    }
  }
}

TEST(BestFirstAllocation, AFailedCandidateIsChosenOnlyWhenNoOtherWorks) {
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const Instance instance(seed);
    BestFirstTaskAllocator allocator;
    auto request = instance.request(allocator);
    request.expandable = nullptr;
    const model::Plan* a = &instance.plans[0];
    const model::Plan* b = &instance.plans[1];
    request.candidates = {a};
    const bool aWorks = allocator.allocate(request).has_value();
    request.candidates = {b};
    const bool bWorks = allocator.allocate(request).has_value();
    request.candidates = {a, b};
    request.failures[a->id] = 1;
    const auto chosen = allocator.allocate(request);
    if (bWorks) {
      ASSERT_TRUE(chosen);
      EXPECT_EQ(chosen->plan, b) << "seed " << seed;
    } else if (aWorks) {
      ASSERT_TRUE(chosen);
      EXPECT_EQ(chosen->plan, a) << "seed " << seed << ": the failed one, as nothing else works";
    }
    checked += aWorks && bWorks ? 1 : 0;
  }
  EXPECT_GT(checked, 5);
}

TEST(BestFirstAllocation, AnAgentIdlesOnlyWhenItsTasksAreFull) {
  model::Task task;
  task.id = 1;
  model::State state;
  model::Plan plan;
  plan.entryPoints.resize(1);
  plan.entryPoints[0].task = &task;
  plan.entryPoints[0].state = &state;
  plan.entryPoints[0].maxCardinality = 2;
  AllocationRequest r;
  r.candidates = {&plan};
  for (std::uint64_t i = 1; i <= 3; ++i) {
    r.agents.push_back({AgentId(i), nullptr, true, nullptr, nullptr});
  }
  r.self = AgentId(3);
  const auto a = BestFirstTaskAllocator().allocate(r);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->agentsOn(&plan.entryPoints[0]).size(), 2u);
  EXPECT_EQ(a->agentsOn(nullptr).size(), 1u);
  EXPECT_FALSE(isValidAssignment(r, plan, {&plan.entryPoints[0], nullptr, nullptr}));
}

}  // namespace
}  // namespace knowteam::engine
