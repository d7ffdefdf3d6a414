#pragma once

#include <gtest/gtest.h>

#include <algorithm>

#include "PlanSet.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/engine/runtime/Engine.hpp"
#include "knowteam/engine/runtime/StandardLibrary.hpp"

namespace knowteam::engine::testing {

using namespace std::chrono_literals;

// One engine in step mode on simulated time.
class EngineFixture : public ::testing::Test {
 protected:
  void start(EngineOptions options = {}, EngineSeams seams = {}) {
    model = plans.load();
    ASSERT_NE(model, nullptr);
    if (options.masterPlan.empty()) {
      options.masterPlan = "Master";
    }
    engine = std::make_unique<Engine>(*model, registry, clock, options, Logger{}, seams);
  }
  // n iterations, 100 ms of simulated time apart.
  void steps(int n) {
    for (int i = 0; i < n; ++i) {
      engine->step();
      clock.advance(100ms);
    }
  }
  std::vector<Rule> rules() const {
    std::vector<Rule> out;
    for (const auto& a : engine->ruleLog().entries()) {
      out.push_back(a.rule);
    }
    return out;
  }
  bool applied(Rule r) const {
    const auto all = rules();
    return std::find(all.begin(), all.end(), r) != all.end();
  }
  std::size_t count(Rule r) const { return engine->ruleLog().count(r); }
  // The first application of `rule` whose detail contains `text`, or nullptr.
  std::optional<RuleApplication> find(Rule rule, const std::string& text = {}) const {
    for (const auto& a : engine->ruleLog().entries()) {
      if (a.rule == rule && a.detail.find(text) != std::string::npos) {
        return a;
      }
    }
    return std::nullopt;
  }
  std::string log() const {
    std::string out;
    for (const auto& a : engine->ruleLog().entries()) {
      out += a.toString() + "\n";
    }
    return out;
  }
  const NodeSnapshot& root() {
    snap = engine->snapshot();
    return *snap.root;
  }

  PlanSet plans;
  std::unique_ptr<model::Model> model;
  SimulatedClock clock;
  ImplementationRegistry registry = ImplementationRegistry::withStandardLibrary();
  std::unique_ptr<Engine> engine;
  Snapshot snap;
};

}  // namespace knowteam::engine::testing
