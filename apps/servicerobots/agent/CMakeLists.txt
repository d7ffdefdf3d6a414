# apps/servicerobots/agent: the service robots' agent (thesis §5.2, §12.2) and the experiment of
# the four knowledge configurations, on the simulator of apps/servicerobots.

# The ALICA program the agents run (ServeMaster -> Serve -> Transport), compiled in as text, so
# that no source path is needed at run time; editing a plan file reconfigures.
file(GLOB _srsim_plan_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plans/*)
list(SORT _srsim_plan_files)
set(KNOWTEAM_EMBEDDED_PLANS "")
foreach(_file IN LISTS _srsim_plan_files)
  get_filename_component(_name ${_file} NAME)
  file(READ ${_file} _text)
  string(APPEND KNOWTEAM_EMBEDDED_PLANS
         "      {\"${_name}\", R\"knowteam_plan(${_text})knowteam_plan\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_file})
endforeach()
configure_file(src/EmbeddedPlans.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedPlans.cpp @ONLY)

knowteam_add_library(srsim_agent
  SOURCES
    ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedPlans.cpp
    src/DialogueLink.cpp
    src/Experiment.cpp
    src/KnowledgeConfig.cpp
    src/LiveRobot.cpp
    src/LocationKnowledge.cpp
    src/PathPlanner.cpp
    src/RobotAgent.cpp
    src/RobotSpeechActs.cpp
    src/SearchFrontier.cpp
    src/SummaryPlot.cpp
    src/TransportBehaviours.cpp
    src/WorldModel.cpp
  DEPS knowteam::servicerobots knowteam::engine knowteam::engine_net knowteam::kb
       knowteam::commonsense knowteam::dialogue knowteam::core)
target_include_directories(knowteam_srsim_agent PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

knowteam_add_test(srsim_agent_tests LABEL servicerobots
  SOURCES
    tests/AgentTest.cpp
    tests/DialogueTest.cpp
    tests/ExperimentTest.cpp
    tests/KnowledgeTest.cpp
    tests/LiveRobotTest.cpp
    tests/MiddlewareTest.cpp
    tests/PathPlannerTest.cpp
    tests/WorldModelTest.cpp
  DEPS knowteam::srsim_agent)

# knowteam srsim experiment as users call it (the sensors configuration needs no ConceptNet store;
# the CSV goes into a folder that does not exist yet).
knowteam_add_cli_test(cli.srsim_experiment_small LABEL servicerobots EXIT 0
  MATCH "sensors +3 +[0-9.]+ +[0-9.]+ +10.03 ± 8.52"
  COMMAND srsim experiment --config sensors --tasks 3 --robots 2 --seed 4 --quiet
          --map ${CMAKE_CURRENT_SOURCE_DIR}/../examples/maps/small/Small.tmx
          --csv ${CMAKE_CURRENT_BINARY_DIR}/cli-experiment/new-folder/tasks.csv)
knowteam_add_cli_test(cli.srsim_experiment_bad_config LABEL servicerobots EXIT 1
  MATCH "--config 'maybe': expected sensors, commonsense, human, shared or all"
  COMMAND srsim experiment --config maybe)
# knowteam srsim agent: a robot live, here without a simulator to hear (it only waits).
knowteam_add_cli_test(cli.srsim_agent_alone LABEL servicerobots EXIT 0
  MATCH "robot 2 \\(robot2, id 2, key .*inbox tcp://127.0.0.1:[0-9]+.*\n0 tasks completed"
  COMMAND srsim agent ${CMAKE_CURRENT_SOURCE_DIR}/../examples/maps/small/Small.tmx --id 2
          --seconds 0.2 --connect tcp://127.0.0.1:9 --commands tcp://127.0.0.1:9)
knowteam_add_cli_test(cli.srsim_agent_missing_identity LABEL servicerobots EXIT 1
  MATCH "no-such.id"
  COMMAND srsim agent ${CMAKE_CURRENT_SOURCE_DIR}/../examples/maps/small/Small.tmx
          --identity ${CMAKE_CURRENT_BINARY_DIR}/no-such.id)
