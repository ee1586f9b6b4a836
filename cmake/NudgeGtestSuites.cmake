# One ctest test per few googletest tests, not one per test.
#
# gtest_discover_tests makes every TEST() a process of its own. Each of nudge's test
# executables links OpenCASCADE, assimp, Bullet, FCL and the rest (about 80 shared
# libraries): starting one costs about 0.1 s of CPU in Release and 0.2 s under
# AddressSanitizer, mostly the dynamic loader's symbol lookups, before a test runs. With
# some 1,400 tests that was more than half of the Release suite's CPU time and a third of
# the sanitized suite's (docs/ci.md). Here the tests of a suite share a process, at most
# kChunk of them (so that a suite of 166 bad-input cases still spreads over the cores):
# ctest names such a test after its suite, "Suite" or "Suite#2" for its second chunk. A
# failure prints the failing test's name and output; `tools/test -R Suite` runs a suite.
#
# Used as gtest_discover_tests is: nudge_discover_test_suites(TARGET) after add_executable.
# After each link, this file, run as a script, lists the executable's tests
# (--gtest_list_tests) and writes TARGET_suites.cmake, which ctest includes. A chunk whose
# every test skips (GTEST_SKIP, e.g. the OMPL.app problems where ../shared is absent) exits
# with 77 (tests/support/test_main.cpp) and is reported as skipped; one with some tests
# skipped passes, and its output says which.
#
# NUDGE_SWEEP_SUITES (set before calling, suites separated by '|') names the suites that
# sweep every bundled scene end to end; their tests get the ctest label `sweep`, which the
# sanitized suite leaves to the Release suite (tools/sanitize, docs/ci.md).

if(CMAKE_SCRIPT_MODE_FILE)
  cmake_policy(SET CMP0057 NEW)  # if(IN_LIST)
  # Script mode: -DEXECUTABLE= -DOUTPUT= -DWORKING_DIRECTORY= -DTIMEOUT= -DSWEEP_SUITES=
  execute_process(COMMAND "${EXECUTABLE}" --gtest_list_tests
                  WORKING_DIRECTORY "${WORKING_DIRECTORY}"
                  TIMEOUT ${TIMEOUT}
                  OUTPUT_VARIABLE listing ERROR_VARIABLE errors RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    file(REMOVE "${OUTPUT}")
    message(FATAL_ERROR "Listing the tests of ${EXECUTABLE} failed (${status}):\n${listing}${errors}")
  endif()
  string(REPLACE "\n" ";" lines "${listing}")
  set(kChunk 8)
  set(script "")
  set(suite "")
  # Writes the tests gathered in `filter` as one ctest test.
  macro(flush_chunk)
    if(NOT filter STREQUAL "")
      set(name "${suite}")
      if(chunk GREATER 1)
        set(name "${suite}#${chunk}")
      endif()
      string(APPEND script
        "add_test([==[${name}]==] [==[${EXECUTABLE}]==] [==[--gtest_filter=${filter}]==])\n"
        "set_tests_properties([==[${name}]==] PROPERTIES WORKING_DIRECTORY [==[${WORKING_DIRECTORY}]==]"
        " SKIP_RETURN_CODE 77${labels})\n")
      set(filter "")
      set(count 0)
      math(EXPR chunk "${chunk} + 1")
    endif()
  endmacro()
  foreach(line IN LISTS lines)
    if(line MATCHES "^([^ #][^ ]*)\\.( .*)?$")
      # A suite: in column 0, ending with '.', maybe followed by "  # TypeParam = ...".
      flush_chunk()
      set(suite "${CMAKE_MATCH_1}")
      set(labels "")
      string(REPLACE "|" ";" sweeps "${SWEEP_SUITES}")
      if(suite IN_LIST sweeps)
        set(labels " LABELS sweep")
      endif()
      set(chunk 1)
      set(count 0)
    elseif(line MATCHES "^  ([^ ]+)( .*)?$" AND NOT suite STREQUAL "")
      # A test of it, maybe followed by "  # GetParam() = ...".
      if(count EQUAL kChunk)
        flush_chunk()
      endif()
      if(filter STREQUAL "")
        set(filter "${suite}.${CMAKE_MATCH_1}")
      else()
        string(APPEND filter ":${suite}.${CMAKE_MATCH_1}")
      endif()
      math(EXPR count "${count} + 1")
    endif()
  endforeach()
  flush_chunk()
  file(WRITE "${OUTPUT}.new" "${script}")
  file(RENAME "${OUTPUT}.new" "${OUTPUT}")
  return()
endif()

function(nudge_discover_test_suites target)
  set(list_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_suites.cmake")
  set(include_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_suites_include.cmake")
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND "${CMAKE_COMMAND}" -DEXECUTABLE=$<TARGET_FILE:${target}> -DOUTPUT=${list_file}
            -DWORKING_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR} -DTIMEOUT=60
            "-DSWEEP_SUITES=${NUDGE_SWEEP_SUITES}"
            -P "${CMAKE_CURRENT_FUNCTION_LIST_FILE}"
    VERBATIM)
  file(WRITE "${include_file}"
    "if(EXISTS [==[${list_file}]==])\n"
    "  include([==[${list_file}]==])\n"
    "else()\n"
    "  add_test(${target}_NOT_BUILT ${target}_NOT_BUILT)\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${include_file}")
endfunction()
