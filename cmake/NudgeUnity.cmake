# Unity builds (cmake -DNUDGE_UNITY_BUILD=ON; tools/setup and tools/sanitize turn it on).
#
# Each group of cmake/NudgeUnityGroups.cmake is compiled as one translation unit, so the
# heavy headers (Eigen, nlohmann/json, yaml-cpp, gtest, Bullet, CLI11) are parsed, and their
# templates instantiated and optimised, once per group instead of once per file: the build
# takes about half the CPU time (measured on a fresh clone, see the README's CI section).
# The groups are written by cmake/unity_groups.py, which checks that their files' local
# names do not clash; files in no group (new ones) are compiled on their own, so a new file
# never breaks this build. If an edit makes two grouped files clash (the compiler then
# reports a redefinition in a unity_*.cxx file), rerun the script as its header says, or
# build with -DNUDGE_UNITY_BUILD=OFF. Ordinary developer builds leave it OFF: with it, an
# edit recompiles the file's whole group.
option(NUDGE_UNITY_BUILD "Compile the grouped sources of each target as one unit each" OFF)
include(${CMAKE_CURRENT_LIST_DIR}/NudgeUnityGroups.cmake)
if(NUDGE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC warns about a class with a member of an anonymous-namespace type when the class is
  # not in the main file, which every grouped .cpp is in a unity build (the unity_*.cxx is).
  add_compile_options(-Wno-subobject-linkage)
endif()

# Call in the folder whose CMakeLists.txt adds `target` (source properties are per folder).
function(nudge_unity target)
  if(NOT NUDGE_UNITY_BUILD)
    return()
  endif()
  string(REPLACE "-" "_" name "${target}")
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set(index 0)
  foreach(group IN LISTS NUDGE_UNITY_GROUPS_${name})
    string(REPLACE "|" ";" files "${group}")
    list(TRANSFORM files PREPEND "${PROJECT_SOURCE_DIR}/")
    set_source_files_properties(${files} PROPERTIES UNITY_GROUP "${name}_${index}")
    math(EXPR index "${index} + 1")
  endforeach()
endfunction()
