# libs/agent: the KnowTeam agent runtime (DESIGN.md §6): one Agent from one configuration,
# composing engine, team channel, knowledge base, solvers, dialogue, commonsense and world model;
# plugins loaded with dlopen.
knowteam_add_library(agent
  SOURCES
    # config (AgentConfig, loadAgentConfig)
    src/AgentConfigFile.cpp
    # plugins (PluginLoader): the object library knowteam_agent_plugins below
    # runtime (Agent)
    src/Agent.cpp
    src/AgentCycle.cpp
    src/AgentEngine.cpp
    src/AgentKnowledge.cpp
    src/AgentSpeech.cpp
    src/KnowledgeCycle.cpp
    src/TeamLink.cpp
    src/behaviours/AskKnowledge.cpp
    src/behaviours/KnowledgeBehaviours.cpp
    src/behaviours/Parameters.cpp
    src/behaviours/Publish.cpp
    src/behaviours/SolveQuery.cpp
    src/behaviours/Tell.cpp
    src/behaviours/WaitForAnswer.cpp
  DEPS knowteam::core knowteam::kb knowteam::engine knowteam::solvers_engine knowteam::solvers_asp
       knowteam::dialogue knowteam::net knowteam::engine_net knowteam::commonsense
       knowteam::worldmodel
  PRIVATE_DEPS ${CMAKE_DL_LIBS})

# plugins (PluginLoader, docs/formats/plugins.md) ---------------------------------------------
# The loader is an object library of its own, linked into knowteam_agent, so that its tests build
# without the rest of the runtime. knowteam/agent/Version.hpp comes from PROJECT_VERSION.
configure_file(${CMAKE_SOURCE_DIR}/cmake/KnowTeamVersion.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/knowteam/agent/Version.hpp @ONLY)
add_library(knowteam_agent_plugins OBJECT
  src/PluginAbi.cpp
  src/PluginElf.cpp
  src/PluginError.cpp
  src/PluginImplementations.cpp
  src/PluginLibrary.cpp
  src/PluginLoader.cpp)
target_include_directories(knowteam_agent_plugins PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(knowteam_agent_plugins PUBLIC knowteam::core knowteam::engine
  knowteam::worldmodel ${CMAKE_DL_LIBS})
knowteam_target_options(knowteam_agent_plugins)
target_link_libraries(knowteam_agent PUBLIC knowteam_agent_plugins)
# What a plugin compiles against (KnowTeam::plugin): every include folder the runtime's headers
# need, as -isystem, and nothing to link; the package config for plugin projects
# (<build>/KnowTeamConfig.cmake, install component plugin_sdk) and knowteam_add_plugin().
add_library(knowteam_plugin INTERFACE)
add_library(KnowTeam::plugin ALIAS knowteam_plugin)
target_include_directories(knowteam_plugin SYSTEM INTERFACE
  $<TARGET_PROPERTY:knowteam_agent,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(knowteam_plugin INTERFACE
  $<TARGET_PROPERTY:knowteam_agent,INTERFACE_COMPILE_DEFINITIONS>)
target_compile_features(knowteam_plugin INTERFACE cxx_std_20)
include(KnowTeamAddPlugin)
include(KnowTeamPluginHost)
include(KnowTeamPackage)
knowteam_write_package(knowteam_plugin)
if(KNOWTEAM_BUILD_TESTS)
  add_subdirectory(tests/plugins)
  knowteam_add_test(agent_plugin_tests LABEL agent
    SOURCES
      tests/PluginLoaderTest.cpp
      tests/PluginEngineTest.cpp
    DEPS knowteam_agent_plugins)
  knowteam_export_for_plugins(agent_plugin_tests
    LIBRARIES knowteam::core knowteam::engine knowteam::kb)
  target_compile_definitions(agent_plugin_tests PRIVATE ${KNOWTEAM_FIXTURE_PLUGINS}
    KNOWTEAM_FIXTURE_PLANS="${CMAKE_CURRENT_SOURCE_DIR}/tests/plugins/plans"
    KNOWTEAM_FIXTURE_NOT_A_PLUGIN="${CMAKE_CURRENT_SOURCE_DIR}/tests/plugins/not-a-plugin.so")
  add_dependencies(agent_plugin_tests fixture_good fixture_other_version fixture_other_abi
    fixture_undefined fixture_no_symbol fixture_throws fixture_twice_a fixture_twice_b
    fixture_other)
  # `knowteam codegen --plugin` on the fixture plans, the project built with CMake against this
  # build folder, loaded by plugin_check (and its symbols found in the knowteam executable).
  add_executable(plugin_check tests/plugins/PluginCheck.cpp)
  target_link_libraries(plugin_check PRIVATE knowteam_agent_plugins)
  knowteam_export_for_plugins(plugin_check LIBRARIES knowteam::core knowteam::engine knowteam::kb)
  knowteam_target_options(plugin_check)
  add_dependencies(plugin_check fixture_good)
  if(KNOWTEAM_BUILD_APPS)  # needs the knowteam executable
    add_test(NAME agent.codegen_plugin
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/plugins/codegen-plugin.sh
              $<TARGET_FILE:knowteam> $<TARGET_FILE:plugin_check> ${CMAKE_COMMAND}
              ${CMAKE_BINARY_DIR}/agent-codegen-plugin ${CMAKE_CURRENT_SOURCE_DIR}/tests/plugins/plans
              ${CMAKE_BINARY_DIR} $<TARGET_FILE:fixture_good>)
    set_tests_properties(agent.codegen_plugin PROPERTIES LABELS agent TIMEOUT 600)
    knowteam_add_cli_test(cli.codegen_plugin_bad_name LABEL agent EXIT 1
      MATCH "plugin name '9lives' must start with a letter"
      COMMAND codegen ${CMAKE_CURRENT_SOURCE_DIR}/tests/plugins/plans
              --out ${CMAKE_BINARY_DIR}/agent-codegen-bad-name --plugin 9lives)
  endif()
endif()

# config: the agent configuration file (docs/formats/agent-config.md)
knowteam_add_test(agent_config_tests LABEL agent
  SOURCES tests/AgentConfigTest.cpp
  DEPS knowteam::agent knowteam::testing)

# runtime: agents of the example team (examples/teams/tidyup) in one process
if(KNOWTEAM_BUILD_TESTS)
  knowteam_add_test(agent_tests LABEL agent TIMEOUT 300
    SOURCES tests/AgentTest.cpp
    DEPS knowteam::agent knowteam::testing)
  knowteam_export_for_plugins(agent_tests
    LIBRARIES knowteam::core knowteam::kb knowteam::engine knowteam::worldmodel knowteam::agent)
  target_compile_definitions(agent_tests PRIVATE
    KNOWTEAM_TIDYUP_PLUGIN="$<TARGET_FILE:tidyup>"
    KNOWTEAM_OTHER_VERSION_PLUGIN="$<TARGET_FILE:fixture_other_version>")
  add_dependencies(agent_tests tidyup fixture_other_version)
endif()

# team processes: the tidy-up team (examples/teams/tidyup) as three `knowteam agent` processes
# over tcp (tests/team/*.py, Python 3 standard library only; free loopback ports, a temporary
# folder of their own each, so they may run beside each other and beside other tests).
# scripts/setup.sh installs python3; without it these tests would silently be missing.
if(KNOWTEAM_BUILD_TESTS AND KNOWTEAM_BUILD_APPS)
  find_package(Python3 3.8 REQUIRED COMPONENTS Interpreter)
  foreach(scenario failover sigint)
    add_test(NAME agent.team_${scenario}
      COMMAND ${Python3_EXECUTABLE} -B ${CMAKE_CURRENT_SOURCE_DIR}/tests/team/team_${scenario}.py
              $<TARGET_FILE:knowteam> $<TARGET_FILE:tidyup>
              ${CMAKE_SOURCE_DIR}/examples/teams/tidyup)
    set_tests_properties(agent.team_${scenario} PROPERTIES LABELS agent TIMEOUT 600)
  endforeach()
endif()

# `knowteam agent` refusing what cannot start: exit 1, the place, nothing started.
if(KNOWTEAM_BUILD_TESTS AND KNOWTEAM_BUILD_APPS)
  set(_tidyup ${CMAKE_SOURCE_DIR}/examples/teams/tidyup)
  set(_configs ${CMAKE_CURRENT_BINARY_DIR}/cli-configs)
  file(WRITE ${_configs}/misspelt.yaml
    "identity: ${_tidyup}/keys/alpha.id\ninbox: ipc://${_configs}/in\noutbox: ipc://${_configs}/out\n"
    "peers: [{identity: ${_tidyup}/keys/alice.pub, role: human}]\nteacher: [alice]\n")
  file(GENERATE OUTPUT ${_configs}/other-version.yaml CONTENT
    "identity: ${_tidyup}/keys/alpha.id\nplans: {folders: ${_tidyup}/plans, master: Tidy}\nplugins: [$<TARGET_FILE:fixture_other_version>]\n")
  file(WRITE ${_configs}/no-plugin.yaml
    "identity: ${_tidyup}/keys/alpha.id\nplans: {folders: ${_tidyup}/plans, master: Tidy}\n")
  knowteam_add_cli_test(cli.agent_misspelt_key LABEL agent EXIT 1
    MATCH "misspelt.yaml:5:1 \\[teacher\\]: unknown key 'teacher' \\(did you mean 'teachers'\\?\\)"
    COMMAND agent --config ${_configs}/misspelt.yaml)
  knowteam_add_cli_test(cli.agent_missing_config LABEL agent EXIT 1
    MATCH "nothere.yaml: cannot open the configuration"
    COMMAND agent --config ${_configs}/nothere.yaml)
  knowteam_add_cli_test(cli.agent_plugin_of_another_version LABEL agent EXIT 1
    MATCH "libfixture_other_version.so: built against KnowTeam 0.0.9.*nobody implements behaviour 'Patrol'.*nobody implements behaviour 'Carry'"
    COMMAND agent --config ${_configs}/other-version.yaml)
  knowteam_add_cli_test(cli.agent_missing_implementations LABEL agent EXIT 1
    MATCH "2 problem\\(s\\).*nobody implements behaviour 'Patrol' \\(20, .*Patrol.beh\\)"
    COMMAND agent --config ${_configs}/no-plugin.yaml)
endif()
