# Benchmark programs: each prints a table and writes JSON under build/bench (make bench).
function(knowteam_add_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE knowteam::core nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  knowteam_target_options(${name})
endfunction()

knowteam_add_bench(bench_core bench_core.cpp)

knowteam_add_bench(csp_suite csp_suite.cpp)
target_link_libraries(csp_suite PRIVATE knowteam::solvers Ceres::ceres)
