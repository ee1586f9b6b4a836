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
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    NUDGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    NUDGE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    NUDGE_OMPLAPP_DIR="${NUDGE_OMPLAPP_DIR}"
    NUDGE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
endfunction()

nudge_add_test_folder(core nudge_core)
nudge_add_test_folder(collision nudge_collision PkgConfig::BULLET_F64 fcl Threads::Threads)
nudge_add_test_folder(tools nudge_core)
