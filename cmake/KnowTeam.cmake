# Helpers every KnowTeam library, app, test and benchmark uses, so that warnings, sanitizers and
# test labels are set in one place.

# GCC 12 at -O3 (Release) reports std::string code inlined from libstdc++ as overlapping or
# out-of-bounds memcpy (false positives, GCC bugs 105329, 105651); those three warnings are off
# for that one combination only, so a Release build does not fail on them.
set(_kt_gcc12_o3 "$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>,$<CONFIG:Release>>")
set(KNOWTEAM_WARNINGS
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual -Wcast-align
  -Wunused -Wmisleading-indentation -Wimplicit-fallthrough
  $<$<CXX_COMPILER_ID:GNU>:-Wduplicated-cond -Wlogical-op>
  $<${_kt_gcc12_o3}:-Wno-restrict> $<${_kt_gcc12_o3}:-Wno-stringop-overflow>
  $<${_kt_gcc12_o3}:-Wno-array-bounds>)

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
  # For tests that compile code against the project's libraries (studio.codegen_compiles).
  set(KNOWTEAM_SANITIZE_FLAGS "-fsanitize=${_kt_san} -fno-omit-frame-pointer")
endif()

# The fuzz preset (clang) instruments every library for libFuzzer's coverage feedback.
if(KNOWTEAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KNOWTEAM_FUZZ needs clang (cmake --preset fuzz)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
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

# knowteam_add_fuzzer(<name> SOURCES ... DEPS ... [CORPUS <dir>] [RUNS <n>] [SECONDS <s>] [LABEL <l>])
# A libFuzzer target (LLVMFuzzerTestOneInput). It is built only in the clang fuzz preset
# (build/fuzz); the normal build registers the CTest test fuzz.<name>, which builds the fuzz preset
# if needed and runs the fuzzer from the seed corpus for at most RUNS inputs and SECONDS seconds
# with a fixed seed (scripts/run-fuzzer.sh). A crash, leak or sanitizer report fails the test and
# leaves the input in build/fuzz/artifacts/.
function(knowteam_add_fuzzer name)
  cmake_parse_arguments(ARG "" "CORPUS;RUNS;SECONDS;LABEL" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_RUNS)
    set(ARG_RUNS 100000)
  endif()
  if(NOT ARG_SECONDS)
    set(ARG_SECONDS 60)
  endif()
  if(NOT ARG_CORPUS)
    set(ARG_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${name})
  endif()
  if(KNOWTEAM_FUZZ)
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPS})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    knowteam_target_options(${name})
  elseif(KNOWTEAM_BUILD_TESTS)
    math(EXPR _timeout "${ARG_SECONDS} + 600")
    add_test(NAME fuzz.${name}
      COMMAND ${CMAKE_SOURCE_DIR}/scripts/run-fuzzer.sh ${name} ${ARG_CORPUS} ${ARG_RUNS} ${ARG_SECONDS})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS "${ARG_LABEL};fuzz" TIMEOUT ${_timeout}
      RESOURCE_LOCK fuzz-build)
  endif()
endfunction()
