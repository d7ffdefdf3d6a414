#pragma once

#include <cstddef>
#include <memory>
#include <mutex>

#include "knowteam/engine/constraints/Solver.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"

namespace knowteam::solvers::asp {

class QueryCache;

struct AspSolverOptions {
  // Composed queries kept registered but off between uses (their guard false, so they take no
  // part in any model): a behaviour asking the same problem again skips registering and grounding
  // it. A kept query is registered anew once the knowledge base has grounded anything since.
  // 0: every query is registered and unregistered again.
  std::size_t cachedQueries = 8;
};

// The ASP knowledge base as a solver (thesis ch. 7, §6.2). Constraints are ASP rule bodies on
// conditions with pluginName "ASP" (or an AspConstraint as the part's code); a query becomes ONE
// extension query on the agent's knowledge base:
//   knowteam_sol(KT_0,..,KT_n) :- body_1, .., body_k.
//   1 { knowteam_chosen(KT_0,..,KT_n) : knowteam_sol(KT_0,..,KT_n) } 1 :- knowteam_sol(_,..,_).
//   #minimize { .. : .., knowteam_chosen(KT_0,..,KT_n) }.   (each optimisation statement)
// solved once for one (optimal) model and turned off again (kept for the next identical query,
// AspSolverOptions::cachedQueries) or unregistered, so the knowledge base's models are as before
// (the latest snapshot is that solve's). existsSolution: a tuple is chosen in the model found;
// getSolution: the (optimal) model's tuple, clingo numbers as SolverValue::integer, every other
// symbol (strings too) as SolverValue::symbol. Which of several equally good tuples is chosen is
// clingo's choice and may differ from call to call (its heuristics learn across solves); an
// optimisation statement with a unique optimum fixes it. The first model decides: for a
// knowledge base with several answer sets, one without a tuple may come first.
// A part it cannot read throws InputError naming the part's origin, before the knowledge base is
// touched. Thread-safe: queries on one solver run one after the other.
class AspSolver : public engine::Solver {
 public:
  // The knowledge base must outlive the solver.
  explicit AspSolver(kb::KnowledgeBase& kb, AspSolverOptions options = {});
  ~AspSolver() override;  // unregisters the queries it kept
  AspSolver(const AspSolver&) = delete;
  AspSolver& operator=(const AspSolver&) = delete;

  bool existsSolution(const engine::ConstraintProblem& problem) override;
  engine::Solution getSolution(const engine::ConstraintProblem& problem) override;

  // The extension query's rules for a problem, as they are handed to the knowledge base.
  static std::string queryProgram(const engine::ConstraintProblem& problem);

 private:
  engine::Solution solve(const engine::ConstraintProblem& problem, bool optimise);

  std::mutex mutex_;
  std::unique_ptr<QueryCache> queries_;
};

}  // namespace knowteam::solvers::asp
