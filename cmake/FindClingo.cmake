# FindClingo: clingo 5.4.1 as Debian ships it.
#   library: /usr/lib/libclingo.so from package `gringo`
#   headers: clingo.h / clingo.hh from the source package, cached by scripts/setup.sh in
#            $KNOWTEAM_CACHE/clingo-5.4.1/include (default ~/.cache/knowteam)
# Defines the imported target Clingo::clingo; its headers are SYSTEM (-isystem) because they
# trigger deprecation warnings that would otherwise break -Werror.

set(_clingo_cache "$ENV{KNOWTEAM_CACHE}")
if(NOT _clingo_cache)
  if(DEFINED ENV{XDG_CACHE_HOME})
    set(_clingo_cache "$ENV{XDG_CACHE_HOME}/knowteam")
  else()
    set(_clingo_cache "$ENV{HOME}/.cache/knowteam")
  endif()
endif()

find_path(Clingo_INCLUDE_DIR clingo.hh
  HINTS ${CLINGO_INCLUDE_HINT} "${_clingo_cache}/clingo-5.4.1/include"
  NO_DEFAULT_PATH)
find_path(Clingo_INCLUDE_DIR clingo.hh)
find_library(Clingo_LIBRARY NAMES clingo libclingo.so.3 PATHS /usr/lib)

if(Clingo_INCLUDE_DIR AND EXISTS "${Clingo_INCLUDE_DIR}/clingo.h")
  file(STRINGS "${Clingo_INCLUDE_DIR}/clingo.h" _clingo_ver REGEX "#define CLINGO_VERSION \"")
  string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" Clingo_VERSION "${_clingo_ver}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Clingo
  REQUIRED_VARS Clingo_LIBRARY Clingo_INCLUDE_DIR
  VERSION_VAR Clingo_VERSION
  FAIL_MESSAGE "clingo not found: run scripts/setup.sh (installs package gringo and caches the headers)")

if(Clingo_FOUND AND NOT TARGET Clingo::clingo)
  add_library(Clingo::clingo SHARED IMPORTED)
  set_target_properties(Clingo::clingo PROPERTIES
    IMPORTED_LOCATION "${Clingo_LIBRARY}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${Clingo_INCLUDE_DIR}"
    INTERFACE_INCLUDE_DIRECTORIES "${Clingo_INCLUDE_DIR}")
endif()
mark_as_advanced(Clingo_INCLUDE_DIR Clingo_LIBRARY)
