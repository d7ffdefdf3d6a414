# libs/net: pub/sub middleware on ZeroMQ and Cap'n Proto (DESIGN.md §2 "net").

# Generated schema code lands in <build>/libs/net/generated/knowteam/net/schemas/, included as
# "knowteam/net/schemas/<Name>.capnp.h".
set(CAPNPC_SRC_PREFIX ${CMAKE_CURRENT_SOURCE_DIR}/schemas)
set(CAPNPC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated/knowteam/net/schemas)
file(MAKE_DIRECTORY ${CAPNPC_OUTPUT_DIR})
capnp_generate_cpp(net_schema_srcs net_schema_hdrs
  schemas/NetStats.capnp
  schemas/EngineMessages.capnp
  schemas/TopicMessage.capnp)

knowteam_add_library(net
  SOURCES
    src/Address.cpp
    src/Context.cpp
    src/CurveKeyPair.cpp
    src/Decoder.cpp
    src/DropReason.cpp
    src/Envelope.cpp
    src/BufferPool.cpp
    src/FramePool.cpp
    src/MessagePool.cpp
    src/PgmEnvironment.cpp
    src/Publisher.cpp
    src/SchemaNames.cpp
    src/SegmentFrames.cpp
    src/Sockets.cpp
    src/StatsReporter.cpp
    src/Subscriber.cpp
    src/TeamKeyStore.cpp
    src/TrafficMonitor.cpp
    src/ZapAuthenticator.cpp
    ${net_schema_srcs}
  DEPS knowteam::core cppzmq CapnProto::capnp PkgConfig::openpgm)
target_include_directories(knowteam_net PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The decoder's fuzz body, shared by the libFuzzer target and the test that replays the corpus.
add_library(knowteam_net_fuzzbody STATIC fuzz/DecoderFuzzBody.cpp)
target_link_libraries(knowteam_net_fuzzbody PUBLIC knowteam::net)
knowteam_target_options(knowteam_net_fuzzbody)

knowteam_add_fuzzer(net_decoder_fuzzer
  SOURCES fuzz/DecoderFuzzer.cpp fuzz/DecoderFuzzBody.cpp
  DEPS knowteam::net
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus
  LABEL net RUNS 50000 SECONDS 60)

if(KNOWTEAM_BUILD_TESTS)
  set(CAPNPC_SRC_PREFIX ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set(CAPNPC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated/knowteam/net/test)
  file(MAKE_DIRECTORY ${CAPNPC_OUTPUT_DIR})
  capnp_generate_cpp(net_test_srcs net_test_hdrs tests/TestMessages.capnp)
  knowteam_add_test(net_tests LABEL net
    SOURCES
      tests/AddressTest.cpp
      tests/NetTestSupport.cpp
      tests/CurveTest.cpp
      tests/DecoderTest.cpp
      tests/FuzzCorpusTest.cpp
      tests/MulticastTest.cpp
      tests/PubSubTest.cpp
      tests/SegmentedTest.cpp
      tests/ZeroCopyTest.cpp
      tests/StatsTest.cpp
      tests/TeamKeyStoreTest.cpp
      tests/ThreeHostsTest.cpp
      ${net_test_srcs}
    DEPS knowteam::net knowteam_net_fuzzbody)
  target_compile_definitions(net_tests PRIVATE
    KNOWTEAM_NET_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus")
endif()

# Writes the seed corpus of the decoder fuzzer (committed in fuzz/corpus/).
add_executable(net_make_seed_corpus EXCLUDE_FROM_ALL fuzz/MakeSeedCorpus.cpp)
target_link_libraries(net_make_seed_corpus PRIVATE knowteam::net)
knowteam_target_options(net_make_seed_corpus)

# The engine's team channel over the middleware (an adapter beside the thing it adapts): its own
# library, so libs/net itself does not depend on the engine.
add_library(knowteam_engine_net STATIC
  adapters/src/EngineMessageCodec.cpp
  adapters/src/NetworkTeamChannel.cpp)
add_library(knowteam::engine_net ALIAS knowteam_engine_net)
target_include_directories(knowteam_engine_net PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/adapters/include)
target_link_libraries(knowteam_engine_net PUBLIC knowteam::net knowteam::engine)
knowteam_target_options(knowteam_engine_net)
if(KNOWTEAM_BUILD_TESTS)
  knowteam_add_test(engine_net_tests LABEL net
    SOURCES adapters/tests/NetworkTeamChannelTest.cpp tests/NetTestSupport.cpp
    DEPS knowteam::engine_net)
  target_include_directories(engine_net_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
endif()
