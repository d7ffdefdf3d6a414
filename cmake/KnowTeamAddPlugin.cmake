# knowteam_add_plugin(<name> SOURCES ... [INCLUDE_DIRS ...] [LINK_LIBRARIES ...])
# A KnowTeam plugin (docs/formats/plugins.md): the MODULE library lib<name>.so, compiled against
# KnowTeam's headers (KnowTeam::plugin) and linked against none of its libraries: their symbols
# come from the executable that loads it (knowteam, built with ENABLE_EXPORTS). Undefined symbols
# are allowed at link time and resolved when the agent opens the plugin (dlopen RTLD_NOW), which
# reports any that are not there. KNOWTEAM_PLUGIN_NAME is the target's name.
# Used by plugin projects (find_package(KnowTeam)) and by KnowTeam's own fixture plugins.
function(knowteam_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;INCLUDE_DIRS;LINK_LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "knowteam_add_plugin(${name}): no SOURCES")
  endif()
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE KnowTeam::plugin ${ARG_LINK_LIBRARIES})
  target_include_directories(${name} PRIVATE ${ARG_INCLUDE_DIRS})
  target_compile_definitions(${name} PRIVATE KNOWTEAM_PLUGIN_NAME="${name}")
  set_target_properties(${name} PROPERTIES
    CXX_EXTENSIONS OFF
    POSITION_INDEPENDENT_CODE ON)
endfunction()
