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
# The CSP solver through the engine's solver interface against CspSolver directly.
knowteam_add_bench(csp_engine csp_engine.cpp)
target_link_libraries(csp_engine PRIVATE knowteam::solvers_engine)

# kb: externals scalability, wrapper overhead, filter latency, extension-query cycles (issue 3).
foreach(_kb_bench kb_externals kb_wrapper kb_filter kb_extension)
  knowteam_add_bench(${_kb_bench} ${_kb_bench}.cpp)
  target_link_libraries(${_kb_bench} PRIVATE knowteam::kb)
endforeach()

# kb teaching (issue 19): Inform throughput and latency end to end over libs/dialogue, restart
# on the journal, and the cost of order independence against one section per Inform.
knowteam_add_bench(kb_teach kb_teach.cpp kb_teach_agent.cpp)
target_link_libraries(kb_teach PRIVATE knowteam::dialogue)

# net: round-trip time against raw ZeroMQ, ROS 1 and Fast DDS (bench/net_rtt*, libs/net never links
# the peers). The peers live in bin/bench-peers so that `make bench` runs only net_rtt itself.
set(CAPNPC_SRC_PREFIX ${CMAKE_CURRENT_SOURCE_DIR})
set(CAPNPC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${CAPNPC_OUTPUT_DIR})
capnp_generate_cpp(net_rtt_capnp_srcs net_rtt_capnp_hdrs net_rtt.capnp)
knowteam_add_bench(net_rtt net_rtt.cpp net_rtt_floor.cpp net_rtt_process.cpp net_rtt_report.cpp
  net_rtt_zmq.cpp ${net_rtt_capnp_srcs})
target_link_libraries(net_rtt PRIVATE knowteam::net)
target_include_directories(net_rtt PRIVATE ${CAPNPC_OUTPUT_DIR})
target_compile_definitions(net_rtt PRIVATE KNOWTEAM_NET_RTT_PEERS="${CMAKE_BINARY_DIR}/bin/bench-peers")
pkg_check_modules(roscpp IMPORTED_TARGET roscpp std_msgs)
if(roscpp_FOUND)
  add_executable(net_rtt_ros net_rtt_ros.cpp)
  # ROS 1 headers use std::allocator<void>::rebind, which C++20 removed.
  set_target_properties(net_rtt_ros PROPERTIES CXX_STANDARD 17
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/bench-peers)
  target_link_libraries(net_rtt_ros PRIVATE PkgConfig::roscpp)
  add_dependencies(net_rtt net_rtt_ros)
endif()
find_package(fastrtps QUIET)
if(fastrtps_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/net_rtt_fastdds.cpp)
  add_executable(net_rtt_fastdds net_rtt_fastdds.cpp)
  set_target_properties(net_rtt_fastdds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/bench-peers)
  target_link_libraries(net_rtt_fastdds PRIVATE fastrtps fastcdr)
  add_dependencies(net_rtt net_rtt_fastdds)
endif()

# commonsense: import rate and query latency on real ConceptNet data (../shared/conceptnet).
foreach(_cn_bench cn_import cn_query)
  knowteam_add_bench(${_cn_bench} ${_cn_bench}.cpp)
  target_link_libraries(${_cn_bench} PRIVATE knowteam::commonsense SQLite::SQLite3 ZLIB::ZLIB
    PkgConfig::httplib Threads::Threads)
  target_compile_definitions(${_cn_bench} PRIVATE
    KNOWTEAM_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
endforeach()

knowteam_add_bench(bench_engine_tick engine_tick.cpp)
target_link_libraries(bench_engine_tick PRIVATE knowteam::engine)

# The team (issue 5): allocation for large teams, and a team of 100 engines at 30 Hz.
knowteam_add_bench(team_alloc team_alloc.cpp)
target_link_libraries(team_alloc PRIVATE knowteam::engine)
knowteam_add_bench(team_run team_run.cpp)
target_link_libraries(team_run PRIVATE knowteam::engine)

# servicerobots: simulator ticks on the department map (issue 11).
knowteam_add_bench(srsim_tick srsim_tick.cpp)
target_link_libraries(srsim_tick PRIVATE knowteam::servicerobots)
target_compile_definitions(srsim_tick PRIVATE KNOWTEAM_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")

# solvers/asp: ASP query latency through the engine and the ASP solver against a direct extension
# query (issue 6).
knowteam_add_bench(asp_query asp_query.cpp)
target_link_libraries(asp_query PRIVATE knowteam::solvers_asp)

# The agent runtime (issue 20): an agent's iteration against a bare engine, its start-up against
# the bare engine's and clingo's grounding, and ten `knowteam agent` processes at 30 Hz. The
# workload is the example team examples/teams/tidyup with its plugin; the in-process benchmarks
# host the plugin, so they export the libraries' symbols as `knowteam` does.
foreach(_agent_bench agent_step agent_startup)
  knowteam_add_bench(${_agent_bench} ${_agent_bench}.cpp)
  knowteam_export_for_plugins(${_agent_bench} LIBRARIES knowteam::core knowteam::kb
    knowteam::net knowteam::engine knowteam::engine_net knowteam::solvers
    knowteam::solvers_engine knowteam::solvers_asp knowteam::dialogue knowteam::worldmodel
    knowteam::agent)
  target_compile_definitions(${_agent_bench} PRIVATE
    KNOWTEAM_TIDYUP_DIR="${CMAKE_SOURCE_DIR}/examples/teams/tidyup"
    KNOWTEAM_TIDYUP_PLUGIN="$<TARGET_FILE:tidyup>")
  add_dependencies(${_agent_bench} tidyup)
endforeach()
if(TARGET knowteam)
  knowteam_add_bench(agent_team agent_team.cpp)
  target_link_libraries(agent_team PRIVATE knowteam::agent)  # headers of AgentBench.hpp
  target_compile_definitions(agent_team PRIVATE
    KNOWTEAM_TIDYUP_DIR="${CMAKE_SOURCE_DIR}/examples/teams/tidyup"
    KNOWTEAM_TIDYUP_PLUGIN="$<TARGET_FILE:tidyup>" KNOWTEAM_CLI="$<TARGET_FILE:knowteam>")
  add_dependencies(agent_team knowteam tidyup)
endif()
