# Helpers every KnowTeam library, app, test and benchmark uses, so that warnings, sanitizers and
# test labels are set in one place.

set(KNOWTEAM_WARNINGS
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual -Wcast-align
  -Wunused -Wmisleading-indentation -Wduplicated-cond -Wlogical-op -Wimplicit-fallthrough)

# Applies KnowTeam's compile options (warnings, -Werror, sanitizers) to one of its own targets.
function(knowteam_target_options target)
  target_compile_options(${target} PRIVATE ${KNOWTEAM_WARNINGS})
  if(KNOWTEAM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(KNOWTEAM_SANITIZE)
  string(REPLACE ";" "," _kt_san "${KNOWTEAM_SANITIZE}")
  add_compile_options(-fsanitize=${_kt_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_kt_san})
endif()

# knowteam_add_library(<name> SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# Creates knowteam_<name> with alias knowteam::<name>, public headers in include/.
function(knowteam_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(knowteam_${name} ${ARG_SOURCES})
  add_library(knowteam::${name} ALIAS knowteam_${name})
  target_include_directories(knowteam_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(knowteam_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  knowteam_target_options(knowteam_${name})
endfunction()

# knowteam_add_test(<name> LABEL <label> SOURCES ... [DEPS ...])
# One GoogleTest executable; every test in it is registered with CTest under <label>.
function(knowteam_add_test name)
  cmake_parse_arguments(ARG "" "LABEL;TIMEOUT" "SOURCES;DEPS" ${ARGN})
  if(NOT KNOWTEAM_BUILD_TESTS)
    return()
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  knowteam_target_options(${name})
  target_compile_definitions(${name} PRIVATE
    KNOWTEAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    KNOWTEAM_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  gtest_discover_tests(${name}
    PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()

# knowteam_add_cli_test(<name> LABEL <label> EXIT <code> [MATCH <regex>] COMMAND <args...>)
# Runs `knowteam <args...>`; passes when the exit code is <code> and the output matches <regex>.
function(knowteam_add_cli_test name)
  cmake_parse_arguments(ARG "" "LABEL;EXIT;MATCH" "COMMAND" ${ARGN})
  if(NOT KNOWTEAM_BUILD_TESTS)
    return()
  endif()
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DEXIT=${ARG_EXIT} "-DMATCH=${ARG_MATCH}"
            -P ${CMAKE_SOURCE_DIR}/cmake/ExpectOutput.cmake -- $<TARGET_FILE:knowteam> ${ARG_COMMAND})
  set_tests_properties(${name} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT 60)
endfunction()
