knowteam_add_library(kb
  SOURCES
    src/KnowledgeBase.cpp
  DEPS knowteam::core Clingo::clingo)

knowteam_add_test(kb_tests LABEL kb
  SOURCES
    tests/KnowledgeBaseTest.cpp
  DEPS knowteam::kb)
