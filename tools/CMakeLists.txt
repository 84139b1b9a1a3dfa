# Benchmarks: built with the project, never run by ctest.
find_package(benchmark QUIET)
file(GLOB TVPLAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
if(benchmark_FOUND)
  foreach(src ${TVPLAN_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE tvplan_core benchmark::benchmark)
    target_compile_definitions(${name} PRIVATE TVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

# The chapter-9 planner benchmark (tools/bench runs it): a plain program, no Google Benchmark.
find_package(CLI11 REQUIRED)
add_executable(tvplan_bench ${CMAKE_CURRENT_SOURCE_DIR}/tvplan_bench.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cell_series.cpp)
target_link_libraries(tvplan_bench PRIVATE tvplan_core CLI11::CLI11)
target_compile_definitions(tvplan_bench PRIVATE TVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Seed 001's experiments on the corridor scenes (tools/bench-teams runs it; the plot needs cairo).
add_executable(teams_bench ${CMAKE_CURRENT_SOURCE_DIR}/teams_bench.cpp)
target_link_libraries(teams_bench PRIVATE tvplan_core CLI11::CLI11 PkgConfig::CAIRO)

# tvplan against a peer planner (tools/bench-peer): OMPL's RRTConnect on the static Puma
# benchmarks. Optional, because OMPL (and Boost with it) is needed for nothing else.
option(TVPLAN_OMPL_PEER "build tools/ompl_peer (needs libompl-dev)" OFF)
if(TVPLAN_OMPL_PEER)
  find_package(ompl REQUIRED)
  add_executable(ompl_peer ${CMAKE_CURRENT_SOURCE_DIR}/ompl_peer.cpp)
  target_include_directories(ompl_peer PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(ompl_peer PRIVATE tvplan_core CLI11::CLI11 ${OMPL_LIBRARIES})
  target_compile_definitions(ompl_peer PRIVATE TVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# seed 002's DKP study (tools/bench-dkp runs it): a plain program with a cairo plot.
add_executable(dkp_bench ${CMAKE_CURRENT_SOURCE_DIR}/dkp_bench.cpp)
target_link_libraries(dkp_bench PRIVATE tvplan_core CLI11::CLI11 PkgConfig::CAIRO)

# Issue 17: the schedule lower bound at several grid resolutions (tools/bench-time quotes it).
add_executable(schedule_bound_bench ${CMAKE_CURRENT_SOURCE_DIR}/schedule_bound_bench.cpp)
target_link_libraries(schedule_bound_bench PRIVATE tvplan_core CLI11::CLI11)

# Issue 17: the torque lower bound for several time steps and sub-box widths (README, free time).
add_executable(torque_bound_bench ${CMAKE_CURRENT_SOURCE_DIR}/torque_bound_bench.cpp)
target_link_libraries(torque_bound_bench PRIVATE tvplan_core CLI11::CLI11)

# Issue 17: the energy of hand-made base-point paths (README, optimisation paragraph).
add_executable(energy_paths ${CMAKE_CURRENT_SOURCE_DIR}/energy_paths.cpp)
target_link_libraries(energy_paths PRIVATE tvplan_core)

# The space-time oracle and peer (issue 21 item 1, issue 17 item 5): OMPL's RRTConnect over
# (q, t), forward in time within the speed limits. Built with the OMPL peer.
if(TVPLAN_OMPL_PEER)
  add_executable(ompl_spacetime ${CMAKE_CURRENT_SOURCE_DIR}/ompl_spacetime.cpp)
  target_include_directories(ompl_spacetime PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(ompl_spacetime PRIVATE tvplan_core CLI11::CLI11 ${OMPL_LIBRARIES})
endif()

# Issue 17: a solved trajectory retimed earlier and repaired (arrival/retime_repair.h).
add_executable(retime_repair_bench ${CMAKE_CURRENT_SOURCE_DIR}/retime_repair_bench.cpp)
target_link_libraries(retime_repair_bench PRIVATE tvplan_core CLI11::CLI11)
add_executable(fastest_timing_bench ${CMAKE_CURRENT_SOURCE_DIR}/fastest_timing_bench.cpp)
target_link_libraries(fastest_timing_bench PRIVATE tvplan_core CLI11::CLI11)

# Issue 21 item 1: a torque-limited state-space search as an oracle (tools/torque_oracle.cpp).
add_executable(torque_oracle ${CMAKE_CURRENT_SOURCE_DIR}/torque_oracle.cpp)
target_link_libraries(torque_oracle PRIVATE tvplan_core CLI11::CLI11)
add_executable(phase_reach_probe ${CMAKE_CURRENT_SOURCE_DIR}/phase_reach_probe.cpp)
target_link_libraries(phase_reach_probe PRIVATE tvplan_core CLI11::CLI11)

# Issue 17 item 5: the proven lower bound along a written path (arrival/path_bound.h).
add_executable(path_bound ${CMAKE_CURRENT_SOURCE_DIR}/path_bound.cpp)
target_link_libraries(path_bound PRIVATE tvplan_core CLI11::CLI11)
