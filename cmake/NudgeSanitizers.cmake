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
  add_link_options(-fsanitize=address,undefined)
  # ASan makes each test slower; the sanitizer build is for finding bugs, not timing.
  message(STATUS "nudge: building with AddressSanitizer + UndefinedBehaviorSanitizer")
endif()

if(NUDGE_FUZZ)
  # Coverage instrumentation for libFuzzer in every library the fuzz targets call; the
  # sanitizer runtimes provide the callbacks, so other executables link as usual.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
