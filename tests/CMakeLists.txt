# Tests mirror the tree: tests/core/plan/x_test.cpp tests core/plan/x.cpp, and so on.
include(${PROJECT_SOURCE_DIR}/cmake/NudgeGtestSuites.cmake)
# The suites that plan or min-play every bundled scene through `nudge` (label `sweep`): the
# Release suite runs them; the sanitized suite leaves them out (about 90 s of its CPU), since
# each scene's own tests reach the same code (tools/sanitize, docs/ci.md).
set(NUDGE_SWEEP_SUITES "Models/PlanBundledScene|Models/MinPlayBundled")

# Where the read-only OMPL.app problems live; tests that need them skip with a message
# when the folder is absent.
set(NUDGE_OMPLAPP_DIR "${PROJECT_SOURCE_DIR}/../shared/models/omplapp" CACHE PATH
    "Folder of the OMPL.app benchmark problems (optional)")

# Release: the test code itself at -O1, the code under test at -O3. The builds' time is
# spent compiling gtest's macros (the tests' files are 40 % of the compile time), the suite's
# in the libraries: a quarter less compile time for the tests' files, the suite as fast
# (measured, README "Continuous integration"). The linker may keep a test file's -O1 copy
# of an inline function the libraries also use, which makes the heaviest tests up to a third
# slower; the product is not affected (nothing of the tests is linked into it). Not in the
# sanitizer build: clang with ASan compiles the tests' files as slowly at -O1 as at -O2, and
# at -O0 the linker's picks of unoptimised inline copies made tests up to 20 times slower.
function(nudge_test_code_optimisation target)
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(${target} PRIVATE -O1)  # after the build type's -O3: it wins
  endif()
endfunction()

# googletest's main, but a run whose every test skipped exits with 77 (ctest: skipped).
add_library(nudge_test_main STATIC support/test_main.cpp)
target_link_libraries(nudge_test_main PUBLIC GTest::gtest)

function(nudge_add_test_folder folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  set(target nudge_${folder}_tests)
  add_executable(${target} ${sources})
  nudge_unity(${target})
  nudge_test_code_optimisation(${target})
  target_link_libraries(${target} PRIVATE ${ARGN} nudge_test_main)
  target_compile_definitions(${target} PRIVATE
    NUDGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    NUDGE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    NUDGE_OMPLAPP_DIR="${NUDGE_OMPLAPP_DIR}"
    NUDGE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  nudge_discover_test_suites(${target})  # one ctest test per suite (cmake/NudgeGtestSuites.cmake)
endfunction()

# The independent judge of planned paths (tests/support/fcl_path_judge.h): FCL and the
# judge's own arithmetic, linked by every test target that plans. At the build type's
# optimisation, not the tests' -O1: it walks every path at 10x the planner's resolution.
add_library(nudge_fcl_path_judge STATIC support/fcl_path_judge.cpp)
target_link_libraries(nudge_fcl_path_judge PUBLIC nudge_core PRIVATE fcl)

# Core tests may use a real collision backend (planner tests on bundled scenes).
nudge_add_test_folder(core nudge_core nudge_collision nudge_fcl_path_judge)
nudge_add_test_folder(collision nudge_collision PkgConfig::BULLET_F64 fcl Threads::Threads)
# tinygltf reads path.glb back (tests/support/gltf_reading.h) in the render and tools tests.
find_package(TinyGLTF REQUIRED)
nudge_add_test_folder(tools nudge_core nudge_fcl_path_judge TinyGLTF::TinyGLTF)
nudge_add_test_folder(support nudge_fcl_path_judge)
nudge_add_test_folder(render nudge_render nudge_core)
if(TARGET nudge_tools_tests)
  # The limits test measures loading's peak memory as `nudge-bench load` does; the
  # primitive meshes test checks the solids of its generated assembly.
  target_sources(nudge_tools_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/bench/load_measurement.cpp
                                           ${PROJECT_SOURCE_DIR}/tools/bench/primitive_meshes.cpp)
endif()
foreach(tests nudge_tools_tests nudge_render_tests)
  if(TARGET ${tests} AND TARGET nudge)
    add_dependencies(${tests} nudge)  # they run the executable
  endif()
endforeach()

# The layering of core/ (docs/architecture.md): the tree follows it, and the check fails on
# each kind of include against it, planted in a copy.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME layering
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py ${PROJECT_SOURCE_DIR})
  add_test(NAME layering_check_fails_on_planted_includes
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layers_test.py
                   ${PROJECT_SOURCE_DIR})
endif()

# The report page's 3D viewer in headless Chromium (tests/tools/viewer_browser_test.py):
# skipped, with a message, where chromium is not installed.
if(Python3_Interpreter_FOUND AND TARGET nudge)
  add_test(NAME report_viewer_in_browser
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/viewer_browser_test.py
                   $<TARGET_FILE:nudge> ${PROJECT_SOURCE_DIR}/models/slot-tab/scene.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/viewer_browser_test)
  set_tests_properties(report_viewer_in_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS browser)
  # The same for `nudge min-play`'s page: its witness's pictures and 3D view.
  add_test(NAME min_play_viewer_in_browser
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/viewer_browser_test.py
                   $<TARGET_FILE:nudge> ${PROJECT_SOURCE_DIR}/models/slot-tab/scene.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/min_play_viewer_browser_test min-play)
  set_tests_properties(min_play_viewer_in_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS browser)
  # path.glb against the glTF 2.0 specification's rules (Debian packages no validator).
  add_test(NAME path_glb_structure
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/glb_structure.py
                   $<TARGET_FILE:nudge> ${PROJECT_SOURCE_DIR}/models/slot-tab/scene.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/glb_structure_test)
  set_tests_properties(path_glb_structure PROPERTIES TIMEOUT 120 LABELS browser)
endif()

# Fuzz targets: their corpora replay as ordinary tests in every build; the libFuzzer
# executables themselves are built only with NUDGE_FUZZ=ON (cmake/NudgeSanitizers.cmake).
add_subdirectory(fuzz)

# The Bullet build trap: double headers linked against the float libraries link silently and
# answer wrongly. This probe is built that way on purpose and must detect it.
pkg_check_modules(BULLET_F32 QUIET bullet)
if(BULLET_F32_FOUND)
  add_executable(nudge_bullet_mismatch_probe
    collision/bullet_mismatch_probe.cpp ${PROJECT_SOURCE_DIR}/collision/bullet_self_check.cpp)
  target_include_directories(nudge_bullet_mismatch_probe PRIVATE
    ${PROJECT_SOURCE_DIR} ${BULLET_F32_INCLUDE_DIRS})
  target_compile_definitions(nudge_bullet_mismatch_probe PRIVATE BT_USE_DOUBLE_PRECISION)
  target_link_directories(nudge_bullet_mismatch_probe PRIVATE ${BULLET_F32_LIBRARY_DIRS})
  target_link_libraries(nudge_bullet_mismatch_probe PRIVATE BulletCollision LinearMath)
  add_test(NAME bullet_mismatch_is_detected COMMAND nudge_bullet_mismatch_probe)
  set_tests_properties(bullet_mismatch_is_detected PROPERTIES
    PASS_REGULAR_EXPRESSION "mismatch detected")
endif()

# The sanitizer build's runtime settings (cmake/sanitizer_default_options.cpp): LeakSanitizer
# must survive threads whose dynamic TLS blocks sit where clang 14's runtime misreads them.
if(NUDGE_SANITIZE)
  add_library(nudge_dynamic_tls_block MODULE cmake/dynamic_tls_block.cpp)
  add_executable(nudge_dynamic_tls_probe cmake/dynamic_tls_probe.cpp)
  target_link_libraries(nudge_dynamic_tls_probe PRIVATE ${CMAKE_DL_LIBS} Threads::Threads)
  add_dependencies(nudge_dynamic_tls_probe nudge_dynamic_tls_block)
  add_test(NAME leak_check_survives_dynamic_tls
           COMMAND nudge_dynamic_tls_probe $<TARGET_FILE:nudge_dynamic_tls_block>)
endif()

# The STEP reader's tests write their CAD files with tools/step's writer.
if(TARGET nudge_core_tests)
  target_link_libraries(nudge_core_tests PRIVATE nudge_step_writer)
endif()
# The bundled gearbox's test regenerates its STEP file with the generator nudge-bench runs.
if(TARGET nudge_tools_tests)
  target_sources(nudge_tools_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/bench/gearbox_model.cpp)
  target_link_libraries(nudge_tools_tests PRIVATE nudge_step_writer CLI11::CLI11)
endif()
