# Fuzz targets for the readers of user input (see fuzz_support.h for what counts as a bug):
#   scene_file_fuzz       YAML scenes (core/scene/scene_file.h)
#   ompl_cfg_fuzz         OMPL.app .cfg problems (core/scene/ompl_cfg.h)
#   mesh_loader_fuzz      meshes through assimp (core/scene/mesh_loader.h), as .stl .obj .ply .off
# Each has a seed corpus in corpus/<target>/ and, once a fuzzer found something, the inputs
# that crashed it in regressions/<target>/. In every build, nudge_fuzz_replay_<target>
# replays both folders as a ctest (fuzz_replay.<target>); with NUDGE_FUZZ=ON (clang) the
# libFuzzer executable <target> is built too, which tools/sanitize runs for a bounded time.

add_library(nudge_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(nudge_fuzz_support PUBLIC nudge_core)
target_compile_options(nudge_fuzz_support PRIVATE ${NUDGE_FUZZ_COVERAGE_FLAGS})

set(nudge_fuzz_targets scene_file_fuzz ompl_cfg_fuzz mesh_loader_fuzz)

foreach(target IN LISTS nudge_fuzz_targets)
  set(sources ${target}.cpp)
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  endif()

  add_executable(nudge_fuzz_replay_${target} ${sources} corpus_replay.cpp)
  target_link_libraries(nudge_fuzz_replay_${target} PRIVATE nudge_fuzz_support)
  add_test(NAME fuzz_replay.${target} COMMAND nudge_fuzz_replay_${target} ${inputs})
  set_tests_properties(fuzz_replay.${target} PROPERTIES TIMEOUT 120)

  if(NUDGE_FUZZ)
    add_executable(${target} ${sources})
    target_link_libraries(${target} PRIVATE nudge_fuzz_support)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()

set(NUDGE_FUZZ_TARGETS ${nudge_fuzz_targets} CACHE INTERNAL "libFuzzer targets (tests/fuzz)")
