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
  DEPS knowteam::core)

knowteam_add_fuzzer(fuzz_agent_id LABEL core RUNS 200000 SECONDS 20
  SOURCES fuzz/AgentIdFuzzer.cpp
  DEPS knowteam::core)
