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
    src/Edge.cpp
    src/EdgeQuery.cpp
    src/LineReader.cpp
    src/RestServer.cpp
    src/SearchPath.cpp
    src/Sqlite.cpp
    src/TypicalLocationSearch.cpp
    src/WordNetImporter.cpp
  DEPS knowteam::core knowteam::kb nlohmann_json::nlohmann_json
  PRIVATE_DEPS SQLite::SQLite3 ZLIB::ZLIB PkgConfig::httplib Threads::Threads)

knowteam_add_test(commonsense_tests LABEL commonsense
  SOURCES
    tests/AspNameTest.cpp
    tests/CommonsenseKnowledgeTest.cpp
    tests/ConceptStoreTest.cpp
    tests/RestServerTest.cpp
    tests/SearchTest.cpp
  DEPS knowteam::commonsense ZLIB::ZLIB)
