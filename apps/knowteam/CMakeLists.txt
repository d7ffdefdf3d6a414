add_executable(knowteam
  src/main.cpp
  src/KeysCommands.cpp
  src/NetCommands.cpp
  src/KbCommands.cpp
  src/PlanCommands.cpp
  src/PlanRun.cpp)
target_link_libraries(knowteam PRIVATE knowteam::core knowteam::kb CLI11::CLI11)
target_link_libraries(knowteam PRIVATE knowteam::engine)
target_link_libraries(knowteam PRIVATE knowteam::net)
target_compile_definitions(knowteam PRIVATE KNOWTEAM_VERSION="${PROJECT_VERSION}")
knowteam_target_options(knowteam)

# The CLI as users call it: exit codes and what it prints.
set(_asp ${CMAKE_SOURCE_DIR}/examples/asp)
knowteam_add_cli_test(cli.version LABEL core EXIT 0 MATCH "^knowteam ${PROJECT_VERSION}"
  COMMAND --version)
knowteam_add_cli_test(cli.help LABEL core EXIT 0 MATCH "kb" COMMAND help)
knowteam_add_cli_test(cli.help_kb_solve LABEL core EXIT 0 MATCH "--models" COMMAND help kb solve)
knowteam_add_cli_test(cli.help_unknown LABEL core EXIT 1 MATCH "no command 'frob'"
  COMMAND help frob)
knowteam_add_cli_test(cli.unknown_command LABEL core EXIT 2 COMMAND frobnicate)
knowteam_add_cli_test(cli.kb_solve LABEL kb EXIT 0 MATCH "Answer: 6\n.*SATISFIABLE\nModels: 6\n"
  COMMAND kb solve ${_asp}/colouring.lp --models 0)
knowteam_add_cli_test(cli.kb_solve_limit LABEL kb EXIT 0 MATCH "Models: 2\\+"
  COMMAND kb solve ${_asp}/colouring.lp -n 2)
knowteam_add_cli_test(cli.kb_solve_syntax_error LABEL kb EXIT 1
  MATCH "broken.lp:3:[0-9]+-[0-9]+: error: syntax error"
  COMMAND kb solve ${_asp}/broken.lp)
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
