# libs/dialogue: speech acts and the dialogue manager (DESIGN.md §2 "dialogue").
set(CAPNPC_SRC_PREFIX ${CMAKE_CURRENT_SOURCE_DIR}/schemas)
set(CAPNPC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated/knowteam/dialogue/schemas)
file(MAKE_DIRECTORY ${CAPNPC_OUTPUT_DIR})
capnp_generate_cpp(dialogue_schema_srcs dialogue_schema_hdrs schemas/SpeechAct.capnp)

pkg_check_modules(sodium REQUIRED IMPORTED_TARGET libsodium)

knowteam_add_library(dialogue
  SOURCES
    src/AccessPolicy.cpp
    src/ActLog.cpp
    src/AdmissionControl.cpp
    src/BeliefStore.cpp
    src/DialogueAgent.cpp
    src/DialogueManager.cpp
    src/GuardedProgram.cpp
    src/Identity.cpp
    src/IdentityFile.cpp
    src/OpenDialogues.cpp
    src/ProgramMentions.cpp
    src/RateLimiter.cpp
    src/Sealer.cpp
    src/SpeechAct.cpp
    src/TaskQueue.cpp
    ${dialogue_schema_srcs}
  DEPS knowteam::kb knowteam::net CapnProto::capnp
  PRIVATE_DEPS PkgConfig::sodium nlohmann_json::nlohmann_json)
target_include_directories(knowteam_dialogue PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)

knowteam_add_test(dialogue_tests LABEL dialogue
  SOURCES
    tests/AccessPolicyTest.cpp
    tests/ActLogTest.cpp
    tests/AdmissionControlTest.cpp
    tests/AdmissionOverNetworkTest.cpp
    tests/BeliefStoreTest.cpp
    tests/DialogueManagerTest.cpp
    tests/DialogueOverNetworkTest.cpp
    tests/GuardedProgramTest.cpp
    tests/OpenDialoguesTest.cpp
    tests/RateLimiterTest.cpp
    tests/SpeechActTest.cpp
    tests/TaskQueueTest.cpp
  DEPS knowteam::dialogue)
