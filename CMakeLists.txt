cmake_minimum_required(VERSION 3.25)
project(nudge VERSION 0.1.0 DESCRIPTION "Design-error analysis for assembly paths" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NUDGE_BUILD_TESTS "Build the test suite" ON)

include(cmake/NudgeDependencies.cmake)
include(cmake/NudgeSanitizers.cmake)
include(cmake/NudgeUnity.cmake)

add_compile_options(-Wall -Wextra -Wpedantic)
# No fused multiply-adds: a*b+c rounds twice, as core/util/rng.h assumes, with every compiler
# (GCC does this in ISO mode already; clang contracts by default where FMA is available),
# so the same seed gives the same samples and paths with GCC and clang.
add_compile_options(-ffp-contract=off)

# Dependencies run one way: tools -> render, collision -> core.
add_subdirectory(core)
add_subdirectory(collision)
if(EXISTS ${PROJECT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
add_subdirectory(tools)
if(NUDGE_SANITIZE AND TARGET nudge-bench)
  # The sanitizer build (tools/sanitize) is for the test suite and the fuzzers only.
  set_target_properties(nudge-bench PROPERTIES EXCLUDE_FROM_ALL ON)
endif()

if(NUDGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
