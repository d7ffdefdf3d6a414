# KnowTeam Studio (issue 12): the server library behind `knowteam studio` and `knowteam codegen`,
# and the web front end in web/ (TypeScript, built by npm from scripts/setup.sh).
knowteam_add_library(studio
  SOURCES
    src/AgentKbConsole.cpp
    src/CodeGenerator.cpp
    src/EmbeddedSimulator.cpp
    src/JsonIds.cpp
    src/KbConsole.cpp
    src/LiveMonitor.cpp
    src/PlanFolder.cpp
    src/ServiceRobotView.cpp
    src/StudioServer.cpp
    src/WumpusView.cpp
  DEPS knowteam::core knowteam::engine knowteam::net knowteam::commonsense knowteam::dialogue
       knowteam::agent
       knowteam::servicerobots
       knowteam::wumpus nlohmann_json::nlohmann_json
  PRIVATE_DEPS PkgConfig::httplib Threads::Threads)

set(KNOWTEAM_STUDIO_WEB ${CMAKE_CURRENT_SOURCE_DIR}/web/dist CACHE PATH
    "The built Studio web app that `knowteam studio` serves")

knowteam_add_test(studio_tests LABEL studio
  SOURCES
    tests/PlanFolderTest.cpp
    tests/CodeGeneratorTest.cpp
    tests/LiveMonitorTest.cpp
    tests/JsonIdsTest.cpp
    tests/ServiceRobotViewTest.cpp
    tests/EmbeddedSimulatorTest.cpp
    tests/WumpusViewTest.cpp
  DEPS knowteam::studio)
target_compile_definitions(studio_tests PRIVATE
  KNOWTEAM_SMALL_MAP="${CMAKE_SOURCE_DIR}/apps/servicerobots/examples/maps/small/Small.tmx"
  KNOWTEAM_FORMALISMS_PLANS="${CMAKE_CURRENT_SOURCE_DIR}/tests/data/formalisms")

if(KNOWTEAM_BUILD_TESTS)
  add_executable(studio_team_publisher tests/TeamPublisher.cpp)
  target_link_libraries(studio_team_publisher PRIVATE knowteam::net)
  knowteam_target_options(studio_team_publisher)

  # Generated code compiles against the engine and registers every implementation.
  add_test(NAME studio.codegen_compiles
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/codegen-compiles.sh
            $<TARGET_FILE:knowteam> ${CMAKE_CXX_COMPILER} ${CMAKE_BINARY_DIR}/studio-codegen
            ${CMAKE_SOURCE_DIR} $<TARGET_FILE:knowteam_engine> $<TARGET_FILE:knowteam_core>
            ${CMAKE_CURRENT_SOURCE_DIR}/tests/codegen/main.cpp
            $<TARGET_FILE:knowteam_solvers_engine> $<TARGET_FILE:knowteam_solvers>
            $<TARGET_FILE:knowteam_solvers_asp>
            $<TARGET_FILE:knowteam_kb> ${Clingo_INCLUDE_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/tests/data/formalisms)
  set_tests_properties(studio.codegen_compiles PROPERTIES LABELS studio TIMEOUT 300
    ENVIRONMENT "KNOWTEAM_EXTRA_CXXFLAGS=${KNOWTEAM_SANITIZE_FLAGS}")

  # The web app in Debian's chromium, driven by playwright-core (screenshots in build/.../studio-screenshots).
  find_program(KNOWTEAM_NODE node)
  if(KNOWTEAM_NODE)
    add_test(NAME studio.browser
      COMMAND ${KNOWTEAM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/web/tests/browser.test.mjs
              --knowteam $<TARGET_FILE:knowteam> --web ${KNOWTEAM_STUDIO_WEB}
              --fixtures ${CMAKE_SOURCE_DIR}/examples/plans/coffee
              --work ${CMAKE_BINARY_DIR}/studio-browser
              --screenshots ${CMAKE_BINARY_DIR}/studio-screenshots
              --publisher $<TARGET_FILE:studio_team_publisher>
              --srsim-map ${CMAKE_SOURCE_DIR}/apps/servicerobots/examples/maps/small/Small.tmx)
    set_tests_properties(studio.browser PROPERTIES LABELS studio TIMEOUT 240)
  endif()
endif()
target_compile_definitions(knowteam_studio PRIVATE KNOWTEAM_STUDIO_WEB="${KNOWTEAM_STUDIO_WEB}")

# The commands' clear errors on bad input.
knowteam_add_cli_test(cli.codegen_missing LABEL studio EXIT 1 MATCH "no such file or directory"
  COMMAND codegen /nonexistent/plans --out ${CMAKE_BINARY_DIR}/studio-codegen-missing)
knowteam_add_cli_test(cli.codegen_broken LABEL studio EXIT 1
  MATCH "BrokenFile.pml:1:[0-9]+: error: invalid JSON.*error\\(s\\) in the plans; nothing generated"
  COMMAND codegen ${CMAKE_CURRENT_SOURCE_DIR}/tests/data/broken --out ${CMAKE_BINARY_DIR}/studio-codegen-broken)
knowteam_add_cli_test(cli.studio_missing_plans LABEL studio EXIT 1 MATCH "plan folder .*: no such directory"
  COMMAND studio --plans /nonexistent/plans)
knowteam_add_cli_test(cli.studio_missing_srsim_map LABEL studio EXIT 1 MATCH "/nonexistent/Map.tmx"
  COMMAND studio --plans ${CMAKE_SOURCE_DIR}/examples/plans/coffee --srsim-map /nonexistent/Map.tmx)
knowteam_add_cli_test(cli.studio_broken_wumpus_world LABEL studio EXIT 1
  MATCH "outside.wwf \\[playground\\[1\\] \\(7,1\\)\\]: tile is outside the 4x4 world"
  COMMAND studio --plans ${CMAKE_SOURCE_DIR}/examples/plans/coffee
          --wumpus-world ${CMAKE_SOURCE_DIR}/apps/wumpus/tests/data/outside.wwf)
