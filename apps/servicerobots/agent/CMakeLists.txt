# apps/servicerobots/agent: the service robots' agent (thesis §5.2, §12.2) and the experiment of
# the four knowledge configurations, on the simulator of apps/servicerobots.

knowteam_add_library(srsim_agent
  SOURCES
    src/Experiment.cpp
    src/KnowledgeConfig.cpp
    src/LocationKnowledge.cpp
    src/PathPlanner.cpp
    src/RobotAgent.cpp
    src/SearchFrontier.cpp
    src/SummaryPlot.cpp
    src/TransportBehaviours.cpp
    src/WorldModel.cpp
  DEPS knowteam::servicerobots knowteam::engine knowteam::kb knowteam::commonsense
       knowteam::dialogue knowteam::core)
# The ALICA program the agents run (ServeMaster -> Serve -> Transport), read at start.
target_compile_definitions(knowteam_srsim_agent PRIVATE
  KNOWTEAM_SRSIM_PLANS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/plans")

knowteam_add_test(srsim_agent_tests LABEL servicerobots
  SOURCES
    tests/AgentTest.cpp
    tests/ExperimentTest.cpp
    tests/KnowledgeTest.cpp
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
