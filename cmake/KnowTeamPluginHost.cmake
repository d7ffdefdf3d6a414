# knowteam_export_for_plugins(<executable> LIBRARIES <static library targets>...)
# Makes <executable> a host for KnowTeam plugins: its symbols go into its dynamic symbol table
# (ENABLE_EXPORTS, -rdynamic), and each library is linked whole (--whole-archive), so that every
# function of the libraries' headers is there for a plugin, not only those the executable itself
# calls. dlopen resolves a plugin's undefined symbols against them (docs/formats/plugins.md).
function(knowteam_export_for_plugins target)
  cmake_parse_arguments(ARG "" "" "LIBRARIES" ${ARGN})
  set_target_properties(${target} PROPERTIES ENABLE_EXPORTS ON)
  set(_archives)
  foreach(_lib IN LISTS ARG_LIBRARIES)
    if(NOT TARGET ${_lib})
      continue()
    endif()
    get_target_property(_real ${_lib} ALIASED_TARGET)
    if(NOT _real)
      set(_real ${_lib})
    endif()
    target_link_libraries(${target} PRIVATE ${_real})
    list(APPEND _archives "$<TARGET_FILE:${_real}>")
  endforeach()
  if(_archives)
    # Before the executable's objects; the libraries' dependencies follow in the link line.
    target_link_options(${target} PRIVATE
      "LINKER:--whole-archive" ${_archives} "LINKER:--no-whole-archive")
  endif()
endfunction()
