# nudge_core: scene model, configuration space, planners, analysis, reports.
# No Bullet or GL types here; collision/ and render/ implement interfaces declared here.
file(GLOB NUDGE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nudge_core STATIC ${NUDGE_CORE_SOURCES})
nudge_unity(nudge_core)
target_include_directories(nudge_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nudge_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE assimp::assimp yaml-cpp)
target_compile_definitions(nudge_core PUBLIC NUDGE_VERSION="${PROJECT_VERSION}")
