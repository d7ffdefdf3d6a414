// Task allocation for a whole team: the best-first search (BestFirstTaskAllocator) for 10, 50 and
// 100 agents and 5, 10 and 20 tasks. Instance: one plan with one entry point per task (minimum 1,
// maximum 2n/t), 5 roles with seeded random priorities, agents on roles round robin, half of
// them holding an entry point already (similarity), with the look-ahead callback set. Peer in the
// same run: a greedy allocation (each agent in id order takes its best entry point with room,
// then agents move to unfilled minimums), which is what a system without search would do; the
// table shows both times and how much utility the greedy one leaves. Goal (issue 5): 100 agents
// and 10 tasks in at most 10 ms.
//   build/bin/bench/team_alloc [OUTDIR]
#include <cstdio>
#include <deque>
#include <random>

#include "BenchTable.hpp"
#include "knowteam/engine/allocation/TaskAllocator.hpp"

using namespace knowteam;
using namespace knowteam::engine;

namespace {

struct Instance {
  std::deque<model::Task> tasks;
  model::RoleSet roleSet;
  std::deque<model::State> states;
  model::Plan plan;
  AllocationRequest request;

  Instance(int agents, int taskCount, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> real(0.0, 1.0);
    for (int t = 0; t < taskCount; ++t) {
      auto& task = tasks.emplace_back();
      task.id = 100 + t;
    }
    roleSet.defaultPriority = 0.5;
    roleSet.roles.resize(5);
    for (auto& role : roleSet.roles) {
      role.roleSet = &roleSet;
      for (auto& task : tasks) {
        role.taskPriorities[&task] = std::round(real(rng) * 20) / 20;
      }
    }
    plan.id = 1;
    plan.entryPoints.resize(static_cast<std::size_t>(taskCount));
    for (int t = 0; t < taskCount; ++t) {
      auto& ep = plan.entryPoints[static_cast<std::size_t>(t)];
      ep.id = 1000 + t;
      ep.task = &tasks[static_cast<std::size_t>(t)];
      ep.minCardinality = 1;
      ep.maxCardinality = std::max(1, 2 * agents / taskCount);
      ep.state = &states.emplace_back();
      ep.plan = &plan;
    }
    request.candidates = {&plan};
    for (int i = 0; i < agents; ++i) {
      AgentInContext a;
      a.id = AgentId(static_cast<std::uint64_t>(i + 1));
      a.role = &roleSet.roles[static_cast<std::size_t>(i % 5)];
      if (i % 2 == 0) {
        a.currentPlan = &plan;
        a.currentEntryPoint = &plan.entryPoints[static_cast<std::size_t>(i % taskCount)];
      }
      request.agents.push_back(a);
    }
    request.self = request.agents.front().id;
    request.expandable = [](const model::Plan&, const model::EntryPoint&,
                            const std::vector<AgentId>&) { return true; };
  }
};

// Greedy: best entry point with room per agent, then fill minimums from the largest groups.
std::vector<const model::EntryPoint*> greedy(const AllocationRequest& r, const model::Plan& plan) {
  std::vector<const model::EntryPoint*> out(r.agents.size(), nullptr);
  std::vector<int> count(plan.entryPoints.size(), 0);
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    double best = -1e300;
    for (std::size_t e = 0; e < plan.entryPoints.size(); ++e) {
      const auto& ep = plan.entryPoints[e];
      if (count[e] >= ep.maxCardinality) {
        continue;
      }
      double u = r.priorityWeight * r.agents[i].role->priority(ep.task);
      if (r.agents[i].currentEntryPoint == &ep) {
        u += r.similarityWeight;
      }
      if (u > best) {
        best = u;
        out[i] = &ep;
      }
    }
    if (out[i] != nullptr) {
      ++count[static_cast<std::size_t>(out[i] - plan.entryPoints.data())];
    }
  }
  for (std::size_t e = 0; e < plan.entryPoints.size(); ++e) {
    while (count[e] < plan.entryPoints[e].minCardinality) {
      std::size_t from = 0;
      for (std::size_t f = 0; f < count.size(); ++f) {
        from = count[f] > count[from] ? f : from;
      }
      for (std::size_t i = r.agents.size(); i-- > 0;) {
        if (out[i] == &plan.entryPoints[from]) {
          out[i] = &plan.entryPoints[e];
          --count[from];
          ++count[e];
          break;
        }
      }
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  bench::Table table("team_alloc");
  std::printf("%-26s %10s %10s %12s %12s %10s %s\n", "case", "nodes", "ms", "greedy ms", "utility",
              "greedy u", "greedy valid");
  for (const int agents : {10, 50, 100}) {
    for (const int taskCount : {5, 10, 20}) {
      Instance instance(agents, taskCount, 7);
      BestFirstTaskAllocator allocator;
      std::optional<Allocation> result;
      const double ns =
          bench::measure([&] { result = allocator.allocate(instance.request); }, 1, 5);
      std::vector<const model::EntryPoint*> g;
      const double greedyNs =
          bench::measure([&] { g = greedy(instance.request, instance.plan); }, 1, 5);
      const double gu = assignmentUtility(instance.request, instance.plan, g);
      const bool gValid = isValidAssignment(instance.request, instance.plan, g);
      const std::string name =
          std::to_string(agents) + " agents, " + std::to_string(taskCount) + " tasks";
      std::printf("%-26s %10zu %10.3f %12.4f %12.3f %10.3f %s\n", name.c_str(),
                  result ? result->nodes : 0, ns / 1e6, greedyNs / 1e6,
                  result ? result->utility : 0.0, gu, gValid ? "yes" : "no");
      table.add({name, "greedy allocation", ns, greedyNs});
    }
  }
  table.report(bench::outputDir(argc, argv));
  return 0;
}
