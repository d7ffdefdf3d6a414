# Fixture plugins for agent_plugin_tests (libs/agent/CMakeLists.txt), built with
# knowteam_add_plugin as plugin projects build theirs; the test gets their paths as
# compile definitions (KNOWTEAM_FIXTURE_<NAME>).
set(KNOWTEAM_FIXTURE_PLUGINS)

function(knowteam_fixture_plugin name)
  cmake_parse_arguments(ARG "" "SOURCE" "DEFINES" ${ARGN})
  if(NOT ARG_SOURCE)
    set(ARG_SOURCE FixturePlugin.cpp)
  endif()
  knowteam_add_plugin(fixture_${name} SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_SOURCE})
  target_compile_definitions(fixture_${name} PRIVATE FIXTURE_BEHAVIOUR="fixture_${name}" ${ARG_DEFINES})
  set_target_properties(fixture_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/fixture-plugins)
  knowteam_target_options(fixture_${name})
  string(TOUPPER ${name} _upper)
  set(KNOWTEAM_FIXTURE_PLUGINS ${KNOWTEAM_FIXTURE_PLUGINS}
      "KNOWTEAM_FIXTURE_${_upper}=\"$<TARGET_FILE:fixture_${name}>\"" PARENT_SCOPE)
endfunction()

knowteam_fixture_plugin(good SOURCE GoodPlugin.cpp)
knowteam_fixture_plugin(other_version DEFINES KNOWTEAM_PLUGIN_BUILT_AGAINST="0.0.9")
knowteam_fixture_plugin(other_abi DEFINES KNOWTEAM_PLUGIN_ABI=2)
knowteam_fixture_plugin(undefined DEFINES FIXTURE_UNDEFINED)
knowteam_fixture_plugin(no_symbol DEFINES FIXTURE_NO_REGISTRATION)
knowteam_fixture_plugin(throws DEFINES FIXTURE_THROWS)
knowteam_fixture_plugin(twice_a DEFINES FIXTURE_SHARED="Twice")
knowteam_fixture_plugin(twice_b DEFINES FIXTURE_SHARED="Twice")
knowteam_fixture_plugin(other)

set(KNOWTEAM_FIXTURE_PLUGINS ${KNOWTEAM_FIXTURE_PLUGINS} PARENT_SCOPE)
