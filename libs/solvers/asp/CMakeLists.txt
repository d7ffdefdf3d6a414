# The ASP knowledge base as a solver (thesis ch. 7): AspSolver behind the engine's solver
# interface, AspCondition for conditions written as ASP queries.
knowteam_add_library(solvers_asp
  SOURCES
    src/AspCondition.cpp
    src/AspConstraint.cpp
    src/AspQueryProgram.cpp
    src/AspSolver.cpp
    src/AspSyntax.cpp
    src/AspText.cpp
    src/AspValue.cpp
    src/AspVariables.cpp
    src/QueryCache.cpp
  DEPS knowteam::engine knowteam::kb)
target_precompile_headers(knowteam_solvers_asp PRIVATE <clingo.hh>)

knowteam_add_test(solvers_asp_tests LABEL constraints
  SOURCES
    tests/AspConditionTest.cpp
    tests/AspQueryProgramTest.cpp
    tests/AspSolverTest.cpp
    tests/AspVariablesTest.cpp
  DEPS knowteam::solvers_asp)
if(TARGET solvers_asp_tests)
  target_include_directories(solvers_asp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_precompile_headers(solvers_asp_tests PRIVATE <clingo.hh>)
endif()

# Agreement across agents through shared knowledge (an Inform through the dialogue manager).
knowteam_add_test(solvers_asp_agreement_tests LABEL constraints
  SOURCES tests/AspAgreementTest.cpp
  DEPS knowteam::solvers_asp knowteam::dialogue)
if(TARGET solvers_asp_agreement_tests)
  target_precompile_headers(solvers_asp_agreement_tests PRIVATE <clingo.hh>)
endif()

# End to end through an engine; plans are written with the engine tests' PlanSet.
knowteam_add_test(solvers_asp_engine_tests LABEL constraints
  SOURCES tests/AspEngineTest.cpp
  DEPS knowteam::solvers_asp nlohmann_json::nlohmann_json)
if(TARGET solvers_asp_engine_tests)
  target_include_directories(solvers_asp_engine_tests PRIVATE ${CMAKE_SOURCE_DIR}/libs/engine/tests)
  target_precompile_headers(solvers_asp_engine_tests PRIVATE <clingo.hh>)
endif()
