# nudge_render: offscreen pictures of scenes and plans (OSMesa, software rendering), text
# and charts (Cairo with fontconfig/FreeType), PNG files (libspng). GL, OSMesa and Cairo
# types stay inside this folder: callers see render/renderer.h, render/image.h and plain
# structs built from core types.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-ft)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig freetype2)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)

file(GLOB NUDGE_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nudge_render STATIC ${NUDGE_RENDER_SOURCES})
nudge_unity(nudge_render)
target_link_libraries(nudge_render
  PUBLIC nudge_core
  PRIVATE PkgConfig::OSMESA PkgConfig::CAIRO PkgConfig::FONTCONFIG PkgConfig::SPNG)
