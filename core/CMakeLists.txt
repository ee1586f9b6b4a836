# nudge_core: scene model, configuration space, planners, analysis, reports, in one folder
# per stage of the pipeline (docs/architecture.md). No Bullet or GL types here; collision/
# and render/ implement interfaces declared here.
#
# The stages, bottom to top: the one statement of the layering. Each folder is a static
# library nudge_<stage> that links only the stage below it (and so, transitively, the ones
# further down); tools/check_layers.py reads this list and fails the build when a file
# includes a header of a stage above its own (the libraries alone would not: every header
# is reachable through the one include root).
set(NUDGE_CORE_STAGES util geometry scene space plan path analysis solve study report)

find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  file(GLOB_RECURSE layered_files CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/core/*.h ${PROJECT_SOURCE_DIR}/core/*.cpp
    ${PROJECT_SOURCE_DIR}/collision/*.h ${PROJECT_SOURCE_DIR}/collision/*.cpp
    ${PROJECT_SOURCE_DIR}/render/*.h ${PROJECT_SOURCE_DIR}/render/*.cpp)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/layers_checked.stamp
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py ${PROJECT_SOURCE_DIR}
    COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/layers_checked.stamp
    DEPENDS ${layered_files} ${PROJECT_SOURCE_DIR}/tools/check_layers.py
            ${CMAKE_CURRENT_LIST_FILE}
    COMMENT "Checking that includes follow the layering (tools/check_layers.py)"
    VERBATIM)
  add_custom_target(nudge_check_layers DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/layers_checked.stamp)
else()
  message(WARNING "nudge: no Python 3, so the build does not check the layering of core/")
endif()

set(below "")
set(stage_libraries "")
foreach(stage IN LISTS NUDGE_CORE_STAGES)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cpp)
  add_library(nudge_${stage} STATIC ${sources})
  nudge_unity(nudge_${stage})
  target_include_directories(nudge_${stage} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(nudge_${stage} PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json ${below})
  if(TARGET nudge_check_layers)
    add_dependencies(nudge_${stage} nudge_check_layers)
  endif()
  set(below nudge_${stage})
  list(PREPEND stage_libraries nudge_${stage})
endforeach()
target_compile_definitions(nudge_util PUBLIC NUDGE_VERSION="${PROJECT_VERSION}")
target_link_libraries(nudge_scene PRIVATE assimp::assimp yaml-cpp)  # the readers
# The report page's 3D viewer copies three.js from Debian's libjs-three beside the page
# (core/report/report_viewer.h); without it the page says so and links path.glb.
find_path(NUDGE_THREE_JS_DIR build/three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH
          DOC "Folder of three.js (libjs-three) for the report page's 3D viewer")
if(NUDGE_THREE_JS_DIR)
  target_compile_definitions(nudge_report PRIVATE NUDGE_THREE_JS_DIR="${NUDGE_THREE_JS_DIR}")
else()
  message(WARNING "nudge: no three.js (Debian package libjs-three): report pages get no 3D view")
endif()
# OCCT only in a module of its own, core/scene/occt/ (core/scene/occt_reading.h says why):
# libnudge_occt_reading.so beside the nudge executable, which the STEP reader opens with
# dlopen when it reads a CAD file. It includes the one header occt_reading.h of core/ and
# links nothing of nudge.
add_library(nudge_occt_reading MODULE scene/occt/occt_reading.cpp)
target_include_directories(nudge_occt_reading PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(nudge_occt_reading PRIVATE nudge_occt_read)
set_target_properties(nudge_occt_reading PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_dependencies(nudge_scene nudge_occt_reading)  # whatever reads scenes gets the module
set_property(SOURCE scene/occt_module.cpp APPEND PROPERTY
  COMPILE_DEFINITIONS NUDGE_OCCT_MODULE="$<TARGET_FILE:nudge_occt_reading>")
target_link_libraries(nudge_scene PRIVATE ${CMAKE_DL_LIBS})

# All of core/, for collision/, render/, tools/ and the tests.
add_library(nudge_core INTERFACE)
target_link_libraries(nudge_core INTERFACE ${stage_libraries})

# The readers of user input, which the libFuzzer targets (tests/fuzz) drive: with
# NUDGE_FUZZ=ON only these get coverage instrumentation (cmake/NudgeSanitizers.cmake).
# A file with its own compile options is compiled on its own in a unity build.
if(NUDGE_FUZZ_COVERAGE_FLAGS)
  set(nudge_reader_sources scene/scene_file.cpp scene/scene.cpp scene/scene_loader.cpp
      scene/yaml_guards.cpp scene/ompl_cfg.cpp scene/mesh_loader.cpp scene/mesh_file_checks.cpp
      scene/mesh_cleanup.cpp scene/binary_stl.cpp scene/mesh_serialisation.cpp scene/input_ranges.cpp
      geometry/mesh_closure.cpp geometry/triangle_mesh.cpp geometry/pose.cpp util/units.cpp
      util/input_error.cpp util/input_file.cpp util/isolated_call.cpp scene/planner_options.cpp)
  list(TRANSFORM nudge_reader_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  set_source_files_properties(${nudge_reader_sources} PROPERTIES
    COMPILE_OPTIONS "${NUDGE_FUZZ_COVERAGE_FLAGS}")
endif()
