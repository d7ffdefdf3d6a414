# apps/servicerobots: the grid service-robot simulator (DESIGN.md §3, thesis §11.2, §12.2).

# Tiled maps are XML; Debian's libtinyxml2-dev reads them. Found here: only this app uses it.
find_package(tinyxml2 CONFIG REQUIRED)

set(CAPNPC_SRC_PREFIX ${CMAKE_CURRENT_SOURCE_DIR}/schemas)
set(CAPNPC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated/knowteam/servicerobots/schemas)
file(MAKE_DIRECTORY ${CAPNPC_OUTPUT_DIR})
capnp_generate_cpp(servicerobots_schema_srcs servicerobots_schema_hdrs schemas/ServiceRobots.capnp)

knowteam_add_library(servicerobots
  SOURCES
    src/Action.cpp
    src/Event.cpp
    src/Geometry.cpp
    src/GridMap.cpp
    src/ObjectsFile.cpp
    src/Perception.cpp
    src/Placement.cpp
    src/Protocol.cpp
    src/SimulationLoop.cpp
    src/Simulator.cpp
    src/SimulatorClient.cpp
    src/SimulatorServer.cpp
    src/TmxLoader.cpp
    src/World.cpp
    ${servicerobots_schema_srcs}
  DEPS knowteam::core knowteam::net CapnProto::capnp
  PRIVATE_DEPS tinyxml2::tinyxml2)
target_include_directories(knowteam_servicerobots PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)

knowteam_add_test(servicerobots_tests LABEL servicerobots
  SOURCES
    tests/ActionTest.cpp
    tests/BeamingTest.cpp
    tests/ObjectsFileTest.cpp
    tests/PerceptionTest.cpp
    tests/ProtocolTest.cpp
    tests/SimulatorTest.cpp
    tests/TestMaps.cpp
    tests/TmxLoaderTest.cpp
  DEPS knowteam::servicerobots)

# knowteam srsim as users call it.
set(_small ${CMAKE_CURRENT_SOURCE_DIR}/examples/maps/small/Small.tmx)
knowteam_add_cli_test(cli.srsim_check_department LABEL servicerobots EXIT 0
  MATCH "121 x 38 cells, 3694 free, 27 rooms \\(2 bathroom, .*1 kitchen, .*9 workroom, 2 workshop_room\\)\n26 doors \\(26 open\\), 8 cups \\(3 blue, 3 red, 2 yellow\\), 0 humans"
  COMMAND srsim check ${CMAKE_SOURCE_DIR}/../shared/maps/department/Department.tmx)
knowteam_add_cli_test(cli.srsim_check_broken_objects LABEL servicerobots EXIT 1
  MATCH "BadObjects.conf:3 \\[object 7\\]: unknown type 'cup_green'"
  COMMAND srsim check ${_small} --objects ${CMAKE_CURRENT_SOURCE_DIR}/tests/data/BadObjects.conf)
knowteam_add_cli_test(cli.srsim_serve_full_speed LABEL servicerobots EXIT 0
  MATCH "900 ticks \\(30 s simulated\\), 0 commands, 0 robots spawned, [0-9]+ cups beamed, 2 tasks given"
  COMMAND srsim serve ${_small} --factor 0 --seconds 30 --tasks 2 --quiet
          --publish tcp://127.0.0.1:* --commands tcp://127.0.0.1:*)
add_subdirectory(agent)
