#pragma once

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "../constraints/ProblemComposer.hpp"
#include "BehaviourPool.hpp"
#include "knowteam/engine/runtime/Engine.hpp"
#include "knowteam/engine/team/TeamObserver.hpp"

namespace knowteam::engine {

// An element for logs: its name, else its id; "?" for none.
inline std::string nameOf(const model::Element* e) {
  return e == nullptr ? std::string("?") : (e->name.empty() ? std::to_string(e->id) : e->name);
}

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
  void capabilitiesChanged();
  std::vector<AgentId> teamAgents() const;
  const model::Role* roleOf(AgentId agent) const;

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
                                         std::string& problem, const Allocation* forced = nullptr);
  // parent null: the master plan (the whole team); current: the node being re-evaluated.
  AllocationRequest makeRequest(const RunningPlan* parent,
                                const std::vector<const model::Plan*>& candidates,
                                const RunningPlan* current, int depth = 0);
  AllocationRequest makeRequestFor(const std::vector<AgentId>& agents, const RunningPlan* parent,
                                   const std::vector<const model::Plan*>& candidates,
                                   const RunningPlan* current, int depth);
  std::optional<Allocation> allocate(const RunningPlan* parent,
                                     const std::vector<const model::Plan*>& candidates,
                                     const RunningPlan* current);
  bool canExpand(const model::Plan& plan, const model::EntryPoint& ep,
                 const std::vector<AgentId>& agents, const RunningPlan* context, int depth);
  std::vector<AgentId> contextAgents(const RunningPlan* parent) const;
  std::vector<AgentInContext> describeAgents(const std::vector<AgentId>& ids,
                                             const std::vector<const model::Plan*>& candidates,
                                             const RunningPlan* current) const;
  bool reconsider(RunningPlan& node, RunningPlan* parent, bool forced);
  void switchTo(RunningPlan& node, RunningPlan* parent, const model::Plan& plan,
                const model::EntryPoint* ep, const std::string& why);
  void detectConflict(RunningPlan& node, const RunningPlan* parent,
                      const AllocationRequest& request, const Allocation& mine,
                      const std::vector<const model::EntryPoint*>& observed);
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
  void collectOutcomes(RunningPlan& node);
  void log(Rule rule, const RunningPlan& node, std::string detail);
  void snapshotNode(const RunningPlan& node, NodeSnapshot& out) const;
  void publishTree();

  // Constraints (RuleBookConstraints.cpp).
 public:
  // Composes a behaviour's query; called between iterations (QueryService).
  std::variant<ComposedProblem, std::string> compose(const RunningPlan& behaviour,
                                                     const Query& query, Solver& solver) const;

 private:
  std::vector<AgentId> agentsInScope(const RunningPlan& node, const model::Quantifier& q) const;
  void shareSolverResults();

  // The team (RuleBookTeam.cpp).
  void handleMessages();
  void announce();
  void storeDecision(const AllocationAuthorityInfo& info);
  std::vector<AgentId> syncInvolved(const model::Synchronisation& sync) const;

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
  ConstraintCode constraints_;
  TimePoint lastSolverResult_{};
  std::map<const model::Behaviour*, ImplementationRegistry::BehaviourFactory> behaviours_;
  std::map<const model::Plan*, std::unique_ptr<UtilityFunction>> utilities_;
  std::map<const model::Placeholder*, const model::AbstractPlan*> placeholders_;
  // The team; observer_ is null without a team channel.
  std::unique_ptr<TeamObserver> observer_;
  std::uint64_t planHash_ = 0;
  std::map<AgentId, const model::Role*> roles_;
  std::uint64_t teamEpoch_ = 1;
  bool announced_ = false;
  bool announceNow_ = false;
  TimePoint lastAnnounce_{};
  TimePoint lastTreeSent_{};
  bool treeSent_ = false;
  PlanTreeInfo lastTree_;
  std::map<AgentId, TimePoint> queried_;
  struct Decision {
    AllocationAuthorityInfo info;
    TimePoint heard;
  };
  // Authority decisions by (parent state, plan or plantype).
  std::map<std::pair<model::ElementId, model::ElementId>, Decision> decisions_;
};

}  // namespace knowteam::engine
