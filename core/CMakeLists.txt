# nudge_core: scene model, configuration space, planners, analysis, reports.
# No Bullet or GL types here; collision/ and render/ implement interfaces declared here.
file(GLOB NUDGE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nudge_core STATIC ${NUDGE_CORE_SOURCES})
nudge_unity(nudge_core)
target_include_directories(nudge_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nudge_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE assimp::assimp yaml-cpp)
target_compile_definitions(nudge_core PUBLIC NUDGE_VERSION="${PROJECT_VERSION}")

# The readers of user input, which the libFuzzer targets (tests/fuzz) drive: with
# NUDGE_FUZZ=ON only these get coverage instrumentation (cmake/NudgeSanitizers.cmake).
# A file with its own compile options is compiled on its own in a unity build.
if(NUDGE_FUZZ_COVERAGE_FLAGS)
  set(nudge_reader_sources scene_file.cpp scene.cpp scene_loader.cpp ompl_cfg.cpp
      mesh_loader.cpp mesh_file_checks.cpp mesh_closure.cpp triangle_mesh.cpp pose.cpp units.cpp
      input_error.cpp isolated_call.cpp planner_options.cpp input_file.cpp input_ranges.cpp)
  list(TRANSFORM nudge_reader_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  set_source_files_properties(${nudge_reader_sources} PROPERTIES
    COMPILE_OPTIONS "${NUDGE_FUZZ_COVERAGE_FLAGS}")
endif()
