# The ALICA engine (DESIGN.md §2 "engine"): model/, io/, runtime/, allocation/, team/, sync/.
# It knows nothing of clingo or ZeroMQ: those come in through its interfaces.
knowteam_add_library(engine
  SOURCES
    src/model/Model.cpp
    src/model/ModelBuilder.cpp
    src/io/CanonicalWriter.cpp
    src/io/Diagnostic.cpp
    src/io/JsonFields.cpp
    src/io/ModelValidator.cpp
    src/io/PlanFileParser.cpp
    src/io/PlanFileParserElements.cpp
    src/io/PlanFileParserFields.cpp
    src/io/PlanFileParserPlans.cpp
    src/io/PlanLoader.cpp
    src/allocation/BestFirstTaskAllocator.cpp
    src/allocation/CapabilityRoleAllocator.cpp
    src/allocation/StaticRoleAllocator.cpp
    src/allocation/TransportRelaxation.cpp
    src/constraints/ProblemComposer.cpp
    src/constraints/Query.cpp
    src/constraints/QueryService.cpp
    src/constraints/SolverResults.cpp
    src/constraints/SolverValue.cpp
    src/runtime/BehaviourContext.cpp
    src/runtime/BehaviourPool.cpp
    src/runtime/BehaviourRun.cpp
    src/runtime/Blackboard.cpp
    src/runtime/Engine.cpp
    src/runtime/ImplementationRegistry.cpp
    src/runtime/Rule.cpp
    src/runtime/RuleBook.cpp
    src/runtime/RuleBookRules.cpp
    src/runtime/RuleBookTree.cpp
    src/runtime/RuleBookConstraints.cpp
    src/runtime/RuleBookTeam.cpp
    src/runtime/RunningPlan.cpp
    src/runtime/Snapshot.cpp
    src/runtime/StandardLibrary.cpp
    src/sync/TeamSyncModule.cpp
    src/team/InProcessTeamNetwork.cpp
    src/team/PlanHash.cpp
    src/team/TeamHarness.cpp
    src/team/TeamObserver.cpp
  DEPS knowteam::core nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)

knowteam_add_test(engine_tests LABEL engine
  SOURCES
    tests/AllocationTest.cpp
    tests/BrokenFilesTest.cpp
    tests/ConstraintTest.cpp
    tests/EngineTest.cpp
    tests/PlanLoaderTest.cpp
    tests/RuleBookTest.cpp
    tests/TeamTest.cpp
  DEPS knowteam::engine)

# The loader against arbitrary bytes: a bounded libFuzzer run is the CTest test fuzz.fuzz_plan_loader.
knowteam_add_fuzzer(fuzz_plan_loader LABEL engine RUNS 20000 SECONDS 30
  SOURCES fuzz/PlanLoaderFuzzer.cpp
  DEPS knowteam::engine)
