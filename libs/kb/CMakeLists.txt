knowteam_add_library(kb
  SOURCES
    src/ClingoText.cpp
    src/ExtensionRewriter.cpp
    src/FilterQuery.cpp
    src/GroundBudget.cpp
    src/PatternIndex.cpp
    src/IndexedModel.cpp
    src/Journal.cpp
    src/KnowledgeBase.cpp
    src/KnowledgeBaseCore.cpp
    src/KnowledgeBaseLessons.cpp
    src/KnowledgeBaseQueries.cpp
    src/LiveProgram.cpp
    src/Operation.cpp
    src/ProgramDependencies.cpp
    src/Snapshot.cpp
    src/Statistics.cpp
    src/Worker.cpp
  DEPS knowteam::core Clingo::clingo Threads::Threads
  PRIVATE_DEPS nlohmann_json::nlohmann_json ZLIB::ZLIB)
# Operations are written with designated initializers that leave the other fields at their
# defaults on purpose; -Wextra would flag every one of them.
target_compile_options(knowteam_kb PRIVATE -Wno-missing-field-initializers)
# clingo.hh is large; every source of the library includes it, so it is precompiled once.
target_precompile_headers(knowteam_kb PRIVATE <clingo.hh>)

knowteam_add_test(kb_tests LABEL kb
  SOURCES
    tests/BudgetTest.cpp
    tests/CompactionTest.cpp
    tests/ConcurrencyTest.cpp
    tests/ExtensionRewriterTest.cpp
    tests/FilterQueryTest.cpp
    tests/JournalTest.cpp
    tests/KnowledgeBaseTest.cpp
    tests/OrderIndependenceTest.cpp
    tests/QueryRegistryTest.cpp
    tests/ThesisListingsTest.cpp
    tests/UpdateCycleTest.cpp
    tests/WorkerTest.cpp
  DEPS knowteam::kb nlohmann_json::nlohmann_json)
# The journal's record format is tested directly.
if(TARGET kb_tests)
  target_include_directories(kb_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(kb_tests PRIVATE -Wno-missing-field-initializers)
  target_precompile_headers(kb_tests PRIVATE <clingo.hh>)
endif()
