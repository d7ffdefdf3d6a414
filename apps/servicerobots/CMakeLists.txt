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
