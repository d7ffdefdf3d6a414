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

# knowteam wumpus as users call it.
set(_wwf ${CMAKE_SOURCE_DIR}/examples/wumpus/two-agents.wwf)
knowteam_add_cli_test(cli.wumpus_classify LABEL wumpus EXIT 0
  MATCH "world: completely solvable.*agent 1 at \\(0,0\\) facing RIGHT: solvable"
  COMMAND wumpus classify ${_wwf})
knowteam_add_cli_test(cli.wumpus_play LABEL wumpus EXIT 0 MATCH "solved: 2 of 2 agents left with gold"
  COMMAND wumpus play ${_wwf} --sharing --quiet)
knowteam_add_cli_test(cli.wumpus_generate LABEL wumpus EXIT 0 MATCH "\"playGroundSize\": 5"
  COMMAND wumpus generate --size 5 --traps 2 --wumpi 2 --agents 3 --seed 4)
knowteam_add_cli_test(cli.wumpus_generate_too_full LABEL wumpus EXIT 1 MATCH "cannot hold"
  COMMAND wumpus generate --size 3 --traps 5 --wumpi 4 --agents 2)
# The original simulator's placement, and what it cannot draw.
set(_gen ${CMAKE_BINARY_DIR}/cli-wumpus)
file(MAKE_DIRECTORY ${_gen})
knowteam_add_cli_test(cli.wumpus_generate_original LABEL wumpus EXIT 0
  MATCH "\\(T trap, W wumpus, G gold[^\n]*\nworld: [^\n]+\nwrote [^\n]*original.wwf"
  COMMAND wumpus generate --placement original --traps 3 --wumpi 3 --agents 2 --seed 3
          -o ${_gen}/original.wwf)
knowteam_add_cli_test(cli.wumpus_generate_no_quiet_cave LABEL wumpus EXIT 1
  MATCH "2x2 world with 2 traps and 0 wumpi, too few caves without breeze and stench"
  COMMAND wumpus generate --placement original --size 2 --traps 2 --wumpi 0)
knowteam_add_cli_test(cli.wumpus_generate_bad_placement LABEL wumpus EXIT 1
  MATCH "--placement: 'bogus' is neither 'thesis' nor 'original'"
  COMMAND wumpus generate --placement bogus)
knowteam_add_cli_test(cli.wumpus_experiment_bad_placement LABEL wumpus EXIT 1
  MATCH "--placement: 'Original' is neither"
  COMMAND wumpus experiment --placement Original)
knowteam_add_cli_test(cli.wumpus_broken_tile LABEL wumpus EXIT 1
  MATCH "outside.wwf \\[playground\\[1\\] \\(7,1\\)\\]: tile is outside the 4x4 world"
  COMMAND wumpus classify ${CMAKE_CURRENT_SOURCE_DIR}/tests/data/outside.wwf)
knowteam_add_cli_test(cli.wumpus_broken_json LABEL wumpus EXIT 1 MATCH "syntax.wwf:4:[0-9]+: not JSON"
  COMMAND wumpus play ${CMAKE_CURRENT_SOURCE_DIR}/tests/data/syntax.wwf)
knowteam_add_cli_test(cli.wumpus_experiment_bad_sharing LABEL wumpus EXIT 1 MATCH "--sharing 'maybe'"
  COMMAND wumpus experiment --sharing maybe)

# Where a single agent's actions go (issue 10): a per-world analysis of the experiment's worlds.
add_executable(wumpus_costs tools/CostAnalysis.cpp)
target_link_libraries(wumpus_costs PRIVATE knowteam::wumpus)
knowteam_target_options(wumpus_costs)
