# OMPL for nudge-bench only (the OMPL comparison, tools/bench/ompl_*.cpp): Debian's
# libompl-dev 1.5.2 ships the CMake config /usr/share/ompl/cmake/omplConfig.cmake, which
# sets OMPL_INCLUDE_DIRS and OMPL_LIBRARIES (libompl plus the Boost serialization/filesystem/
# system libraries and ODE it was built with; Boost and ODE headers come with libompl-dev's
# dependencies). Its pkg-config file is not used: it carries -std=c++14 and a broken
# "-L_link_dirs-NOTFOUND". This wraps the variables in the imported target nudge::ompl
# (headers as SYSTEM, so OMPL's own warnings stay out of the build's -Wall output).
# The config names the unversioned Boost .so files, which only the libboost-*-dev packages
# install and libompl-dev does not pull in; libompl.so.16 records its Boost libraries itself
# (DT_NEEDED) and nudge-bench uses no compiled Boost part, so absolute paths that do not exist
# are left out of the link.
if(NOT TARGET nudge::ompl)
  find_package(ompl 1.5 CONFIG REQUIRED)
  set(_nudge_ompl_libs "")
  foreach(_lib IN LISTS OMPL_LIBRARIES)
    if(IS_ABSOLUTE "${_lib}" AND NOT EXISTS "${_lib}")
      continue()
    endif()
    list(APPEND _nudge_ompl_libs "${_lib}")
  endforeach()
  add_library(nudge::ompl INTERFACE IMPORTED)
  set_target_properties(nudge::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${_nudge_ompl_libs}")
  message(STATUS "OMPL ${OMPL_VERSION} for nudge-bench: ${_nudge_ompl_libs}")
endif()
