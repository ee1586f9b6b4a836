# nudge_collision: Bullet (double-precision build) behind the interface core declares, and
# FCL as the second backend (`--collision fcl`) and the tests' oracle.
find_package(fcl 0.7 REQUIRED)
file(GLOB NUDGE_COLLISION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nudge_collision STATIC ${NUDGE_COLLISION_SOURCES})
nudge_unity(nudge_collision)
target_link_libraries(nudge_collision PUBLIC nudge_core PRIVATE PkgConfig::BULLET_F64 fcl Threads::Threads)
