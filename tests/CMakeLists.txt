# Tests mirror the tree: tests/core/x_test.cpp tests core/x.cpp, and so on.
include(GoogleTest)

# Where the read-only OMPL.app problems live; tests that need them skip with a message
# when the folder is absent.
set(NUDGE_OMPLAPP_DIR "${PROJECT_SOURCE_DIR}/../shared/models/omplapp" CACHE PATH
    "Folder of the OMPL.app benchmark problems (optional)")

function(nudge_add_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  set(target nudge_${folder}_tests)
  add_executable(${target} ${sources})
  nudge_unity(${target})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    NUDGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    NUDGE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    NUDGE_OMPLAPP_DIR="${NUDGE_OMPLAPP_DIR}"
    NUDGE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
endfunction()

# Core tests may use a real collision backend (planner tests on bundled scenes).
nudge_add_test_folder(core nudge_core nudge_collision)
nudge_add_test_folder(collision nudge_collision PkgConfig::BULLET_F64 fcl Threads::Threads)
nudge_add_test_folder(tools nudge_core)
nudge_add_test_folder(render nudge_render nudge_core)
if(TARGET nudge_tools_tests)
  # The limits test measures loading's peak memory as `nudge-bench load` does.
  target_sources(nudge_tools_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/bench/load_measurement.cpp)
endif()
if(TARGET nudge_tools_tests AND TARGET nudge)
  add_dependencies(nudge_tools_tests nudge)  # the CLI tests run the executable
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
