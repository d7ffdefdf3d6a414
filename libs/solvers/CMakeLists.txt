knowteam_add_library(solvers
  SOURCES
    src/csp/CspSolver.cpp
    src/csp/ExpressionParser.cpp
    src/csp/Formula.cpp
    src/csp/Problem.cpp
    src/csp/Rprop.cpp
    src/csp/Tape.cpp
    src/csp/Term.cpp
    src/csp/Violation.cpp
  DEPS knowteam::core)

# The solvers behind the engine's solver interface (DESIGN.md §2 "engine"): the CSP solver as an
# engine::Solver (CspEngineSolver, CspConstraint) and the simple solver. knowteam::solvers above
# stays the pure CSP core, usable without the engine.
knowteam_add_library(solvers_engine
  SOURCES
    src/csp/CspBuilder.cpp
    src/csp/CspEngineSolver.cpp
    src/csp/CspText.cpp
    src/csp/SeedClusters.cpp
    src/simple/SimpleSolver.cpp
    src/simple/SimpleText.cpp
    src/text/PartVariables.cpp
    src/text/Statements.cpp
  DEPS knowteam::solvers knowteam::engine)

knowteam_add_test(solvers_tests LABEL constraints
  SOURCES
    tests/CspSolverTest.cpp
    tests/ExpressionParserTest.cpp
    tests/TapeTest.cpp
    tests/ViolationTest.cpp
  DEPS knowteam::solvers)

knowteam_add_test(solvers_engine_tests LABEL constraints
  SOURCES
    tests/CspEngineSolverTest.cpp
    tests/CspSeedsTest.cpp
    tests/SimpleSolverTest.cpp
  DEPS knowteam::solvers_engine)

# With a real Engine (libs/engine/tests' fixture and plan builder).
knowteam_add_test(solvers_engine_e2e_tests LABEL constraints
  SOURCES tests/EngineSolversTest.cpp
  DEPS knowteam::solvers_engine nlohmann_json::nlohmann_json)
if(TARGET solvers_engine_e2e_tests)
  target_include_directories(solvers_engine_e2e_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/engine/tests)
endif()

knowteam_add_fuzzer(fuzz_csp_expression LABEL constraints RUNS 200000 SECONDS 30
  SOURCES fuzz/ExpressionFuzzer.cpp
  DEPS knowteam::solvers)
add_subdirectory(asp)
