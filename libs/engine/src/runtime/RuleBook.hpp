#pragma once

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "BehaviourPool.hpp"
#include "knowteam/engine/runtime/Engine.hpp"

namespace knowteam::engine {

// The operational semantics: the running-plan tree of one agent and every rule of thesis §3.4.2
// over it. Each iteration visits the tree top-down; at each node the applicable rule with the
// highest priority is applied, again and again (at most maxRuleApplications times), then its
// children are visited. A rule changes only its node's subtree, or sets flags on ancestors that
// their own rules act on in the next iteration, so no node is destroyed while it is visited.
class RuleBook {
 public:
  explicit RuleBook(Engine& engine);
  ~RuleBook();

  void iterate();
  Snapshot snapshot() const;
  std::uint64_t iteration() const { return iteration_; }
  const model::Role* role() const { return role_; }
  void teamChanged() { teamChanged_ = true; }

 private:
  // Binding of implementations at start.
  void bind();
  void collect(const model::AbstractPlan* ap, std::vector<const model::AbstractPlan*>& seen);
  const model::AbstractPlan* resolve(const model::AbstractPlan* ap) const;

  // Rules.
  void visit(RunningPlan& node);
  bool applyPlanRule(RunningPlan& node);
  bool applyBehaviourRule(RunningPlan& node);
  bool tSuccess(RunningPlan& p);
  bool transitions(RunningPlan& p, bool synchronised);
  bool alloc(RunningPlan& p);
  bool adapt(RunningPlan& p);
  bool pTopFail(RunningPlan& p);
  bool pRedo(RunningPlan& p);
  bool pAbort(RunningPlan& p);
  bool pReplace(RunningPlan& p);
  bool pProp(RunningPlan& p);
  bool nExpand(RunningPlan& p);
  bool bSuccess(RunningPlan& b);
  bool bStart(RunningPlan& b);
  bool bAbort(RunningPlan& b);
  bool bRedo(RunningPlan& b);
  bool bProp(RunningPlan& b);

  // Helpers.
  void init();
  void roleAlloc();
  std::unique_ptr<RunningPlan> makeChild(RunningPlan& parent, const model::AbstractPlanUse& use,
                                         std::string& problem);
  std::optional<Allocation> allocate(const RunningPlan& parent,
                                     const std::vector<const model::Plan*>& candidates,
                                     const RunningPlan* current);
  std::vector<const model::Plan*> candidatesFor(const RunningPlan& parent,
                                                const model::AbstractPlan* target) const;
  void enterState(RunningPlan& p, const model::State* state);
  void deactivateChildren(RunningPlan& p);
  void startBehaviour(RunningPlan& b);
  void stopBehaviour(RunningPlan& b);
  void fail(RunningPlan& p);
  void updatePlanStatus(RunningPlan& p);
  bool holds(const model::Condition* c, const RunningPlan& node,
             const model::KeyMapping* mapping = nullptr);
  bool planConditionsHold(const model::Plan& plan, const RunningPlan& context);
  double utilityOf(const model::Plan& plan, const model::EntryPoint& ep);
  void collectOutcomes(RunningPlan& node);
  void log(Rule rule, const RunningPlan& node, std::string detail);
  void snapshotNode(const RunningPlan& node, NodeSnapshot& out) const;
  void publishTree();

  Engine& engine_;
  std::unique_ptr<BehaviourPool> pool_;  // BehaviourThreading::Pool; outlives every run
  const model::Plan* master_ = nullptr;
  std::unique_ptr<RunningPlan> root_;
  const model::Role* role_ = nullptr;
  bool teamChanged_ = true;
  bool reinit_ = false;
  std::uint64_t iteration_ = 0;
  TimePoint now_{};
  std::map<const model::Condition*, std::unique_ptr<Condition>> conditions_;
  std::map<const model::Behaviour*, ImplementationRegistry::BehaviourFactory> behaviours_;
  std::map<const model::Plan*, std::unique_ptr<UtilityFunction>> utilities_;
  std::map<const model::Placeholder*, const model::AbstractPlan*> placeholders_;
  std::vector<model::ElementId> lastStates_;
};

}  // namespace knowteam::engine
