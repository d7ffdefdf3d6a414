add_executable(knowteam
  src/main.cpp
  src/AgentCommand.cpp
  src/AgentConsole.cpp
  src/CnAspCommand.cpp
  src/CnCommands.cpp
  src/CnOutput.cpp
  src/DialogueCommands.cpp
  src/KeysCommands.cpp
  src/NetCommands.cpp
  src/KbCommands.cpp
  src/KbSession.cpp
  src/KbShell.cpp
  src/PlanCommands.cpp
  src/PlanRun.cpp
  src/PlanTeam.cpp
  src/StudioCommands.cpp)
target_link_libraries(knowteam PRIVATE knowteam::core knowteam::kb CLI11::CLI11)
# The kb shell's line editing and history.
pkg_check_modules(libedit REQUIRED IMPORTED_TARGET libedit)
target_link_libraries(knowteam PRIVATE PkgConfig::libedit)
target_link_libraries(knowteam PRIVATE knowteam::engine)
target_link_libraries(knowteam PRIVATE knowteam::net knowteam::engine_net)
target_link_libraries(knowteam PRIVATE knowteam::commonsense)
target_link_libraries(knowteam PRIVATE knowteam::dialogue)
target_link_libraries(knowteam PRIVATE knowteam::agent)  # knowteam agent (libs/agent)
target_link_libraries(knowteam PRIVATE knowteam::studio)
# knowteam wumpus (apps/wumpus)
target_sources(knowteam PRIVATE src/WumpusCommands.cpp src/WumpusNetCommands.cpp)
target_link_libraries(knowteam PRIVATE knowteam::wumpus PkgConfig::httplib)
# knowteam srsim (apps/servicerobots)
target_sources(knowteam PRIVATE src/SrsimCommands.cpp)
target_link_libraries(knowteam PRIVATE knowteam::servicerobots)
# knowteam srsim experiment (apps/servicerobots/agent)
target_sources(knowteam PRIVATE src/SrsimExperiment.cpp)
target_link_libraries(knowteam PRIVATE knowteam::srsim_agent)
target_compile_definitions(knowteam PRIVATE KNOWTEAM_VERSION="${PROJECT_VERSION}")
knowteam_target_options(knowteam)
# Plugins (docs/formats/plugins.md): the agent's plugins are built against the headers only and
# find every library symbol in this executable, which exports them (ENABLE_EXPORTS, -rdynamic)
# and holds each library whole (cmake/KnowTeamPluginHost.cmake).
knowteam_export_for_plugins(knowteam LIBRARIES
  knowteam::core knowteam::kb knowteam::commonsense knowteam::net knowteam::engine
  knowteam::engine_net knowteam::solvers knowteam::solvers_engine knowteam::solvers_asp
  knowteam::dialogue knowteam::worldmodel knowteam::agent)
install(TARGETS knowteam RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

# The CLI as users call it: exit codes and what it prints.
set(_asp ${CMAKE_SOURCE_DIR}/examples/asp)
knowteam_add_cli_test(cli.version LABEL core EXIT 0 MATCH "^knowteam ${PROJECT_VERSION}"
  COMMAND --version)
knowteam_add_cli_test(cli.help LABEL core EXIT 0 MATCH "Subcommands:.*studio" COMMAND help)
knowteam_add_cli_test(cli.help_kb_solve LABEL core EXIT 0 MATCH "--models" COMMAND help kb solve)
knowteam_add_cli_test(cli.help_unknown LABEL core EXIT 1 MATCH "no command 'frob'"
  COMMAND help frob)
knowteam_add_cli_test(cli.unknown_command LABEL core EXIT 2 COMMAND frobnicate)
# `kb solve` prints each answer set as one line of sorted atoms, the lines sorted.
set(_colourings
  "assign\\(1,blue\\) assign\\(2,green\\) assign\\(3,red\\) assign\\(4,green\\)\n"
  "assign\\(1,blue\\) assign\\(2,red\\) assign\\(3,green\\) assign\\(4,red\\)\n"
  "assign\\(1,green\\) assign\\(2,blue\\) assign\\(3,red\\) assign\\(4,blue\\)\n"
  "assign\\(1,green\\) assign\\(2,red\\) assign\\(3,blue\\) assign\\(4,red\\)\n"
  "assign\\(1,red\\) assign\\(2,blue\\) assign\\(3,green\\) assign\\(4,blue\\)\n"
  "assign\\(1,red\\) assign\\(2,green\\) assign\\(3,blue\\) assign\\(4,green\\)\n")
string(JOIN "" _colourings ${_colourings})
knowteam_add_cli_test(cli.kb_solve LABEL kb EXIT 0 MATCH "^${_colourings}$"
  COMMAND kb solve ${_asp}/colouring.lp --models 0)
knowteam_add_cli_test(cli.kb_solve_limit LABEL kb EXIT 0 MATCH "^assign[^\n]*\nassign[^\n]*\n$"
  COMMAND kb solve ${_asp}/colouring.lp -n 2)
knowteam_add_cli_test(cli.kb_solve_optimal LABEL kb EXIT 0 MATCH "^apartment\\(a1\\)\napartment\\(a3\\)\n$"
  COMMAND kb solve ${_asp}/apartment.lp)
knowteam_add_cli_test(cli.kb_solve_unsatisfiable LABEL kb EXIT 0 MATCH "^UNSATISFIABLE\n$"
  COMMAND kb solve ${_asp}/dark.lp)
knowteam_add_cli_test(cli.kb_solve_syntax_error LABEL kb EXIT 1
  MATCH "broken.lp:3:10 \\[section base\\]: error: syntax error, unexpected :-"
  COMMAND kb solve ${_asp}/broken.lp)
knowteam_add_cli_test(cli.kb_run_tasks LABEL kb EXIT 0
  MATCH "\ntrue\nunknown\nquery 1\nnotify 1 \\+filteredTask\\(t1\\) \\+filteredTask\\(t3\\)\n.*notify 1 -filteredTask\\(t1\\) -filteredTask\\(t3\\)\n"
  COMMAND kb run ${_asp}/tasks.kb)
knowteam_add_cli_test(cli.kb_run_robots LABEL kb EXIT 0
  MATCH "^mobile\\(leonardo\\) robot\\(leonardo\\)\n-mobile\\(leonardo\\) robot\\(leonardo\\)\nmobile\\(leonardo\\) robot\\(leonardo\\)\n$"
  COMMAND kb run ${_asp}/robots.kb)
knowteam_add_cli_test(cli.kb_run_bad_command LABEL kb EXIT 1
  MATCH "bad_command.kb:3: .*syntax error"
  COMMAND kb run ${CMAKE_SOURCE_DIR}/libs/kb/tests/data/bad_command.kb)
knowteam_add_cli_test(cli.kb_solve_missing_file LABEL kb EXIT 2 MATCH "/nonexistent/x.lp"
  COMMAND kb solve /nonexistent/x.lp)

# knowteam plan (engine)
set(_alica ${CMAKE_SOURCE_DIR}/../shared/alica-compat)
knowteam_add_cli_test(cli.plan_check_2020 LABEL engine EXIT 0 MATCH "ok: 14 files, 5 plans"
  COMMAND plan check ${_alica}/service-robot-ai)
knowteam_add_cli_test(cli.plan_check_2023 LABEL engine EXIT 0 MATCH "ok: [0-9]+ files, 75 plans"
  COMMAND plan check ${_alica}/rapyuta-alica-tests)
knowteam_add_cli_test(cli.plan_check_missing LABEL engine EXIT 1 MATCH "no such file or directory"
  COMMAND plan check /nonexistent/plans)
knowteam_add_cli_test(cli.plan_check_example LABEL engine EXIT 0 MATCH "ok: 5 files, 2 plans"
  COMMAND plan check ${CMAKE_SOURCE_DIR}/examples/plans/coffee)
knowteam_add_cli_test(cli.plan_run_example LABEL engine EXIT 0
  MATCH "Init .*Alloc .*start behaviour RunFor.*Trans +Coffee: Search -> Deliver.*TSuccess +Coffee/Deliver.*TSuccess +Coffee: task Serve succeeded.*plan Coffee task Serve in Served \\[success\\]"
  COMMAND plan run ${CMAKE_SOURCE_DIR}/examples/plans/coffee --master Coffee --steps 40 --snapshot)
knowteam_add_cli_test(cli.plan_run_missing_implementations LABEL engine EXIT 1
  MATCH "26 element\\(s\\) without an implementation:.*behaviour 'Move' \\(1568825137528"
  COMMAND plan run ${_alica}/service-robot-ai --master ServeMaster --steps 1)
knowteam_add_cli_test(cli.plan_run_defaults LABEL engine EXIT 0 MATCH "Trans +ServeMaster: Stop -> Spawn"
  COMMAND plan run ${_alica}/service-robot-ai --master ServeMaster --steps 3
          --default-behaviour Idle --default-condition AlwaysTrue)
knowteam_add_cli_test(cli.plan_show LABEL engine EXIT 0
  MATCH "plan ServeMaster .*task Default.*behaviour Stop"
  COMMAND plan show ${_alica}/service-robot-ai --master ServeMaster)

# knowteam keys / net (libs/net)
set(_keys ${CMAKE_BINARY_DIR}/cli-test-keys)
knowteam_add_cli_test(cli.keys_make LABEL net EXIT 0 MATCH "team turtles\npublic key [^\n]+\nstored in [^\n]*turtles.key"
  COMMAND keys make turtles --replace --dir ${_keys})
knowteam_add_cli_test(cli.keys_make_bad_name LABEL net EXIT 1 MATCH "team name '../x' must be"
  COMMAND keys make ../x --dir ${_keys})
knowteam_add_cli_test(cli.keys_list_empty LABEL net EXIT 0 MATCH "no team keys in /nonexistent/keys"
  COMMAND keys list --dir /nonexistent/keys)
knowteam_add_cli_test(cli.net_monitor_bad_address LABEL net EXIT 1
  MATCH "udp://x:1.*unknown transport 'udp'" COMMAND net monitor udp://x:1)
knowteam_add_cli_test(cli.net_monitor_quiet LABEL net EXIT 0 MATCH "no traffic yet"
  COMMAND net monitor tcp://127.0.0.1:9 --interval 0.05 --count 1)
knowteam_add_cli_test(cli.net_monitor_missing_team_key LABEL net EXIT 1 MATCH "nobody.key"
  COMMAND net monitor tcp://127.0.0.1:9 --team nobody --key-dir ${_keys})

# knowteam cn (commonsense): real ConceptNet data from ../shared/conceptnet.
set(_cn ${CMAKE_SOURCE_DIR}/../shared/conceptnet)
set(_cndb ${CMAKE_BINARY_DIR}/cli-cn/household.db)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/cli-cn)
file(REMOVE ${_cndb})
knowteam_add_cli_test(cli.cn_import LABEL commonsense EXIT 0
  MATCH "household.csv: 2853 lines \\(dump\\), added [0-9]+, already present [0-9]+, filtered 0, malformed 0"
  COMMAND cn import ${_cn}/household.csv --db ${_cndb} --quiet)
knowteam_add_cli_test(cli.cn_stats LABEL commonsense EXIT 0 MATCH "edges: +2853\n.*/r/AtLocation +544"
  COMMAND cn stats --db ${_cndb})
knowteam_add_cli_test(cli.cn_query_relfrom LABEL commonsense EXIT 0
  MATCH "^4.000\tAtLocation\t/c/en/cup\t/c/en/table.*\n15 edges\n$"
  COMMAND cn query "AtLocation(cup, _)" --db ${_cndb})
knowteam_add_cli_test(cli.cn_query_bad LABEL commonsense EXIT 1 MATCH "expected Rel\\(c\\)"
  COMMAND cn query "AtLocation(cup, table, shelf)" --db ${_cndb})
knowteam_add_cli_test(cli.cn_query_nostore LABEL commonsense EXIT 1 MATCH "no ConceptNet store here"
  COMMAND cn query cup --db /nonexistent/cn.db)
knowteam_add_cli_test(cli.cn_asp LABEL commonsense EXIT 0 MATCH "cs_AtLocation\\(cup,table,4\\)\\."
  COMMAND cn asp "AtLocation(cup, _)" --db ${_cndb})
set_tests_properties(cli.cn_stats cli.cn_query_relfrom cli.cn_query_bad cli.cn_asp
  PROPERTIES DEPENDS cli.cn_import)

# knowteam agent and knowteam teach as two processes.
if(KNOWTEAM_BUILD_TESTS)
  add_test(NAME cli.teach COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/teach.sh $<TARGET_FILE:knowteam>)
  set_tests_properties(cli.teach PROPERTIES LABELS dialogue TIMEOUT 180)
  # Three engines in three processes form a team over the middleware (issue 7).
  add_test(NAME cli.team COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/team.sh $<TARGET_FILE:knowteam>
    ${CMAKE_SOURCE_DIR}/examples/plans/team)
  set_tests_properties(cli.team PROPERTIES LABELS net TIMEOUT 60)
  # the user guide's "Build your own team": its marked blocks run as written (tests/own-team.sh),
  # from an empty folder to a three-agent team with its plugin built against this build folder.
  add_test(NAME cli.own_team COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/own-team.sh
    $<TARGET_FILE:knowteam> ${CMAKE_BINARY_DIR})
  set_tests_properties(cli.own_team PROPERTIES LABELS agent TIMEOUT 1200)

  # The crash test of teaching (issue 19): a fault injector, LD_PRELOAD'ed into the real
  # `knowteam agent`, kills it at every durable write of a teaching session; the test restarts
  # it and checks that what was acknowledged is there, once. One CTest test per crash mode.
  add_library(knowteam_crash_injector SHARED tests/crash/CrashInjector.cpp)
  # Without sanitizers: it is preloaded ahead of their runtime (ASan is told not to mind).
  set_target_properties(knowteam_crash_injector PROPERTIES COMPILE_OPTIONS "" LINK_OPTIONS "")
  knowteam_target_options(knowteam_crash_injector)
  target_link_libraries(knowteam_crash_injector PRIVATE ${CMAKE_DL_LIBS})
  add_executable(teach_crash_tests
    tests/TeachCrashTest.cpp
    tests/crash/AgentSandbox.cpp
    tests/crash/ChildProcess.cpp
    tests/crash/CrashRun.cpp
    tests/crash/TeacherClient.cpp
    tests/crash/TeachingSession.cpp)
  target_link_libraries(teach_crash_tests PRIVATE knowteam::dialogue nlohmann_json::nlohmann_json
    GTest::gtest GTest::gtest_main)
  target_compile_definitions(teach_crash_tests PRIVATE
    KNOWTEAM_BINARY="$<TARGET_FILE:knowteam>"
    KNOWTEAM_CRASH_INJECTOR="$<TARGET_FILE:knowteam_crash_injector>")
  knowteam_target_options(teach_crash_tests)
  add_dependencies(teach_crash_tests knowteam knowteam_crash_injector)
  foreach(_mode BeforeSync Torn)
    add_test(NAME dialogue.teach_crash.${_mode}
      COMMAND teach_crash_tests --gtest_filter=*/${_mode})
    set_tests_properties(dialogue.teach_crash.${_mode} PROPERTIES LABELS dialogue TIMEOUT 180)
  endforeach()
endif()

# knowteam launch: a team as child processes (src/launch, docs/formats/team-launch.md).
add_library(knowteam_launch STATIC
  src/launch/ChildProcess.cpp
  src/launch/ExitStatus.cpp
  src/launch/LaunchFile.cpp
  src/launch/LogMux.cpp
  src/launch/StopSignals.cpp
  src/launch/Supervisor.cpp
  src/launch/TeamState.cpp)
target_include_directories(knowteam_launch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(knowteam_launch PUBLIC knowteam::core)
knowteam_target_options(knowteam_launch)
target_sources(knowteam PRIVATE src/launch/LaunchCommand.cpp)
target_link_libraries(knowteam PRIVATE knowteam_launch)
knowteam_add_test(launch_tests LABEL agent
  SOURCES
    tests/launch/ChildProcessTest.cpp
    tests/launch/LaunchCommandTest.cpp
    tests/launch/LaunchFileTest.cpp
    tests/launch/LauncherRun.cpp
    tests/launch/LogMuxTest.cpp
    tests/launch/SupervisorTest.cpp
    tests/launch/TeamStateTest.cpp
    tests/launch/TestDirectory.cpp
  DEPS knowteam_launch)
if(TARGET launch_tests)
  # The launcher as users run it, for the signal tests.
  target_compile_definitions(launch_tests PRIVATE KNOWTEAM_BINARY="$<TARGET_FILE:knowteam>")
  add_dependencies(launch_tests knowteam)
endif()
