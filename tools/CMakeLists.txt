# The `nudge` command line (tools/nudge/) and the `nudge-bench` benchmark runner
# (tools/bench/), plus scripts.
file(GLOB NUDGE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nudge/*.cpp)
if(NUDGE_CLI_SOURCES)
  add_executable(nudge ${NUDGE_CLI_SOURCES})
  target_link_libraries(nudge PRIVATE nudge_render nudge_collision nudge_core CLI11::CLI11)
endif()

file(GLOB NUDGE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
if(NUDGE_BENCH_SOURCES)
  find_package(fcl 0.7 REQUIRED)
  add_executable(nudge-bench ${NUDGE_BENCH_SOURCES})
  target_link_libraries(nudge-bench PRIVATE nudge_render nudge_collision nudge_core CLI11::CLI11 fcl
                        PkgConfig::BULLET_F64 Threads::Threads)
endif()
