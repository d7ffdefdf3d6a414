knowteam_add_library(core
  SOURCES
    src/AgentId.cpp
    src/ConfigNode.cpp
    src/Error.cpp
    src/Logger.cpp
    src/RecordFile.cpp
    src/SimulatedClock.cpp
    src/SystemClock.cpp
    src/Timer.cpp
    src/TimerQueue.cpp
  DEPS fmt::fmt Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE_DEPS ZLIB::ZLIB yaml-cpp)

knowteam_add_test(core_tests LABEL core
  SOURCES
    tests/AgentIdTest.cpp
    tests/ConfigNodeTest.cpp
    tests/ErrorTest.cpp
    tests/LoggerTest.cpp
    tests/RecordFileTest.cpp
    tests/RingBufferTest.cpp
    tests/SimulatedClockTest.cpp
    tests/SystemClockTest.cpp
  DEPS knowteam::core knowteam::testing)

knowteam_add_fuzzer(fuzz_agent_id LABEL core RUNS 200000 SECONDS 20
  SOURCES fuzz/AgentIdFuzzer.cpp
  DEPS knowteam::core)

# Test support shared by the libraries' tests (as BT.CPP ships one): a scratch folder per test,
# the error a call throws. Header-only; links GoogleTest.
if(KNOWTEAM_BUILD_TESTS)
  add_library(knowteam_testing INTERFACE)
  add_library(knowteam::testing ALIAS knowteam_testing)
  target_include_directories(knowteam_testing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/testing/include)
  target_link_libraries(knowteam_testing INTERFACE knowteam::core GTest::gtest)
endif()
