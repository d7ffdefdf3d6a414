knowteam_add_library(commonsense
  SOURCES
    src/AspName.cpp
    src/AspTranslator.cpp
    src/AssistanceSearch.cpp
    src/CommonsenseKnowledge.cpp
    src/ConceptNetJson.cpp
    src/ConceptNormaliser.cpp
    src/ConceptStore.cpp
    src/ConceptUri.cpp
    src/DumpImporter.cpp
    src/DumpJson.cpp
    src/Edge.cpp
    src/EdgeQuery.cpp
    src/LineReader.cpp
    src/LingeringRead.cpp
    src/RestServer.cpp
    src/SearchPath.cpp
    src/Sqlite.cpp
    src/StoreQueries.cpp
    src/StoreSchema.cpp
    src/StoreWriting.cpp
    src/TypicalLocationSearch.cpp
    src/WordNetImporter.cpp
  DEPS knowteam::core knowteam::kb nlohmann_json::nlohmann_json
  PRIVATE_DEPS SQLite::SQLite3 ZLIB::ZLIB PkgConfig::httplib Threads::Threads)

knowteam_add_test(commonsense_tests LABEL commonsense
  SOURCES
    tests/AspNameTest.cpp
    tests/CommonsenseKnowledgeTest.cpp
    tests/ConceptStoreTest.cpp
    tests/ConceptUriMemoryTest.cpp
    tests/RestServerTest.cpp
    tests/SearchTest.cpp
    tests/StoreUpgradeTest.cpp
  DEPS knowteam::commonsense ZLIB::ZLIB SQLite::SQLite3)
if(TARGET commonsense_tests)
  # Stores the tests build once and share (a few hundred MiB) live in the build tree, not /tmp.
  target_compile_definitions(commonsense_tests PRIVATE
    KNOWTEAM_TEST_STORE_DIR="${CMAKE_CURRENT_BINARY_DIR}/test-stores")
endif()
