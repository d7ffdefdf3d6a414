# apps/wumpus: the extended multi-agent Wumpus World (DESIGN.md §3, thesis §11.1, §12.1).

# The agent's ASP program is compiled in, so the binaries need no data files.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/asp/agent.lp AGENT_LP)
configure_file(src/AgentProgram.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/AgentProgram.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS asp/agent.lp)

set(CAPNPC_SRC_PREFIX ${CMAKE_CURRENT_SOURCE_DIR}/schemas)
set(CAPNPC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated/knowteam/wumpus/schemas)
file(MAKE_DIRECTORY ${CAPNPC_OUTPUT_DIR})
capnp_generate_cpp(wumpus_schema_srcs wumpus_schema_hdrs schemas/Wumpus.capnp)

knowteam_add_library(wumpus
  SOURCES
    src/AspAgent.cpp
    src/Experiment.cpp
    src/Game.cpp
    src/Geometry.cpp
    src/Observation.cpp
    src/Replay.cpp
    src/Simulator.cpp
    src/Solvability.cpp
    src/World.cpp
    src/WorldFile.cpp
    src/WorldGenerator.cpp
    src/WumpusClient.cpp
    src/WumpusServer.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/generated/AgentProgram.cpp
    ${wumpus_schema_srcs}
  DEPS knowteam::core knowteam::kb knowteam::net knowteam::dialogue CapnProto::capnp
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_include_directories(knowteam_wumpus PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)

knowteam_add_test(wumpus_tests LABEL wumpus
  SOURCES
    tests/AspAgentTest.cpp
    tests/ExperimentTest.cpp
    tests/GeneratorTest.cpp
    tests/ProtocolTest.cpp
    tests/SimulatorTest.cpp
    tests/WorldFileTest.cpp
  DEPS knowteam::wumpus)
