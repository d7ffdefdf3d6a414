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

knowteam_add_test(solvers_tests LABEL constraints
  SOURCES
    tests/CspSolverTest.cpp
    tests/ExpressionParserTest.cpp
    tests/TapeTest.cpp
    tests/ViolationTest.cpp
  DEPS knowteam::solvers)

knowteam_add_fuzzer(fuzz_csp_expression LABEL constraints RUNS 200000 SECONDS 30
  SOURCES fuzz/ExpressionFuzzer.cpp
  DEPS knowteam::solvers)
add_subdirectory(asp)
