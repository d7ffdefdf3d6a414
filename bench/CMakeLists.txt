# Benchmark programs: each prints a table and writes JSON/CSV under the folder given as its first
# argument (build/bench by default). They are built into build/bin/bench/; `make bench` runs every
# program there.
function(knowteam_add_bench name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/bench)
  target_link_libraries(${name} PRIVATE knowteam::core nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  knowteam_target_options(${name})
endfunction()

knowteam_add_bench(bench_core bench_core.cpp)

knowteam_add_bench(csp_suite csp_suite.cpp)
target_link_libraries(csp_suite PRIVATE knowteam::solvers Ceres::ceres)
