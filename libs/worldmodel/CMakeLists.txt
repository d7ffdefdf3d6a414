# libs/worldmodel (DESIGN.md §6, thesis §5.2): information buffers, the processing graph that
# feeds the engine, and declarative mappings from buffers to knowledge and the blackboard.
knowteam_add_library(worldmodel
  SOURCES
    src/Buffer.cpp
    src/KnowledgeSink.cpp
    src/Mappings.cpp
    src/Node.cpp
    src/NodeRegistry.cpp
    src/StandardNodes.cpp
    src/WorldModel.cpp
    src/WorldModelConfig.cpp
  DEPS knowteam::core knowteam::kb knowteam::engine nlohmann_json::nlohmann_json)

knowteam_add_test(worldmodel_tests LABEL worldmodel
  SOURCES
    tests/BufferTest.cpp
    tests/ConfigurationTest.cpp
    tests/MappingTest.cpp
    tests/ProcessingGraphTest.cpp
  DEPS knowteam::worldmodel)
