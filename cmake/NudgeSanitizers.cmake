# Sanitizer and fuzzing builds (tools/sanitize drives both in one build folder).
#
# NUDGE_SANITIZE=ON: every target is compiled and linked with AddressSanitizer and
# UndefinedBehaviorSanitizer, frame pointers kept for readable stacks, and any undefined
# behaviour halts the program (-fno-sanitize-recover=all), so a test that triggers it fails.
# Works with clang and gcc. System libraries (Bullet, assimp, yaml-cpp, OSMesa) are not
# instrumented; ASan still sees their heap through the interceptors.
#
# NUDGE_FUZZ=ON (clang only, implies NUDGE_SANITIZE): also builds the libFuzzer targets in
# tests/fuzz/ (-fsanitize=fuzzer on those executables only).
option(NUDGE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NUDGE_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; implies NUDGE_SANITIZE)" OFF)

if(NUDGE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "NUDGE_FUZZ=ON needs clang (libFuzzer); configure with "
                        "-DCMAKE_CXX_COMPILER=clang++ (tools/sanitize does)")
  endif()
  set(NUDGE_SANITIZE ON CACHE BOOL "" FORCE)
endif()

if(NUDGE_SANITIZE)
  set(nudge_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all
                           -fno-omit-frame-pointer)
  add_compile_options(${nudge_sanitize_flags})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # No UBSan checks inside Eigen's and libstdc++'s headers (the file says why); gcc has
    # no ignore list and checks them too, several times slower.
    add_compile_options(-fsanitize-ignorelist=${CMAKE_SOURCE_DIR}/cmake/sanitizer-ignorelist.txt)
  endif()
  add_link_options(-fsanitize=address,undefined)
  # Sanitizer runtime settings every executable carries (the file says why).
  add_library(nudge_sanitizer_default_options OBJECT
              ${CMAKE_CURRENT_LIST_DIR}/sanitizer_default_options.cpp)
  link_libraries(
    $<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:nudge_sanitizer_default_options>)
  # ASan makes each test slower; the sanitizer build is for finding bugs, not timing.
  message(STATUS "nudge: building with AddressSanitizer + UndefinedBehaviorSanitizer")
endif()

# Coverage instrumentation for libFuzzer (-fsanitize=fuzzer-no-link) goes only into the
# sources the fuzz targets drive: the readers of user input (core/CMakeLists.txt lists
# them) and tests/fuzz/. Everywhere else its callbacks on every edge and comparison told
# the fuzzers nothing and made the planners in the sanitized test suite many times slower
# (README, "Continuous integration"). The sanitizer runtimes provide the callbacks, so
# other executables link as usual.
set(NUDGE_FUZZ_COVERAGE_FLAGS "")
if(NUDGE_FUZZ)
  set(NUDGE_FUZZ_COVERAGE_FLAGS -fsanitize=fuzzer-no-link)
endif()
