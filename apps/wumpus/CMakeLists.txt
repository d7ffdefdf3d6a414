# apps/wumpus: the extended multi-agent Wumpus World (DESIGN.md §3, thesis §11.1, §12.1).

# The agent's ASP program is compiled in, so the binaries need no data files.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/asp/agent.lp AGENT_LP)
configure_file(src/AgentProgram.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/AgentProgram.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS asp/agent.lp)

knowteam_add_library(wumpus
  SOURCES
    src/AspAgent.cpp
    src/Game.cpp
    src/Geometry.cpp
    src/Observation.cpp
    src/Simulator.cpp
    src/Solvability.cpp
    src/World.cpp
    src/WorldFile.cpp
    src/WorldGenerator.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/generated/AgentProgram.cpp
  DEPS knowteam::core knowteam::kb knowteam::dialogue
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

knowteam_add_test(wumpus_tests LABEL wumpus
  SOURCES
    tests/AspAgentTest.cpp
    tests/GeneratorTest.cpp
    tests/SimulatorTest.cpp
    tests/WorldFileTest.cpp
  DEPS knowteam::wumpus)
