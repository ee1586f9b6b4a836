# The `nudge` command line (tools/nudge/) and the `nudge-bench` benchmark runner
# (tools/bench/), plus scripts.
file(GLOB NUDGE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nudge/*.cpp)
if(NUDGE_CLI_SOURCES)
  add_executable(nudge ${NUDGE_CLI_SOURCES})
  nudge_unity(nudge)
  target_link_libraries(nudge PRIVATE nudge_render nudge_collision nudge_core CLI11::CLI11)
endif()

file(GLOB NUDGE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
if(NUDGE_BENCH_SOURCES)
  find_package(fcl 0.7 REQUIRED)
  include(${PROJECT_SOURCE_DIR}/cmake/NudgeOmpl.cmake)  # OMPL: the benchmark's comparison only
  add_executable(nudge-bench ${NUDGE_BENCH_SOURCES})
  nudge_unity(nudge-bench)
  target_link_libraries(nudge-bench PRIVATE nudge_render nudge_collision nudge_core CLI11::CLI11 fcl
                        nudge::ompl PkgConfig::BULLET_F64 Threads::Threads)
  # Where `nudge-bench ompl` looks for the OMPL.app problems by default (--omplapp-dir).
  set(NUDGE_BENCH_OMPLAPP_DIR "${PROJECT_SOURCE_DIR}/../shared/models/omplapp" CACHE PATH
      "Folder of the OMPL.app problems nudge-bench ompl runs by default")
  target_compile_definitions(nudge-bench PRIVATE NUDGE_BENCH_OMPLAPP_DIR="${NUDGE_BENCH_OMPLAPP_DIR}")
  # The bundled scenes it runs by default (tools/bench/bundled_scenes.h): the source tree's
  # models/, named here rather than found from __FILE__, which a compiler launcher such as
  # ccache with base_dir makes relative.
  target_compile_definitions(nudge-bench PRIVATE NUDGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The STEP writer (tools/step): the generator of the bundled gearbox (nudge-bench
# gearbox-step) and of the STEP reader's test files. OCCT's modelling and writing libraries
# are linked here only.
add_library(nudge_step_writer STATIC ${CMAKE_CURRENT_SOURCE_DIR}/step/step_assembly_writer.cpp)
target_link_libraries(nudge_step_writer PUBLIC nudge_core PRIVATE nudge_occt_write)
if(TARGET nudge-bench)
  target_link_libraries(nudge-bench PRIVATE nudge_step_writer)
endif()
