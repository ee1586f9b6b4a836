# nudge_render: offscreen pictures of scenes and plans (OSMesa, software rendering), text
# and charts (Cairo with fontconfig/FreeType), PNG files (libspng), glTF files (tinygltf). GL, OSMesa and Cairo
# types stay inside this folder: callers see render/renderer.h, render/image.h and plain
# structs built from core types.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-ft)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig freetype2)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
# glTF export (render/gltf_export.h): Debian's tinygltf, built as a shared library.
find_package(TinyGLTF REQUIRED)

file(GLOB NUDGE_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nudge_render STATIC ${NUDGE_RENDER_SOURCES})
nudge_unity(nudge_render)
target_link_libraries(nudge_render
  PUBLIC nudge_core
  PRIVATE PkgConfig::CAIRO PkgConfig::FONTCONFIG PkgConfig::SPNG ${CMAKE_DL_LIBS}
  PUBLIC TinyGLTF::TinyGLTF)

# OSMesa is loaded with dlopen by its soname when the first picture is drawn, not linked
# (render/osmesa_library.h: it brings LLVM, whose loading cost every nudge process 66 ms).
list(GET OSMESA_LINK_LIBRARIES 0 osmesa_file)
set(osmesa_soname "")
if(CMAKE_OBJDUMP)
  execute_process(COMMAND "${CMAKE_OBJDUMP}" -p "${osmesa_file}" OUTPUT_VARIABLE osmesa_dump ERROR_QUIET)
  if(osmesa_dump MATCHES "SONAME +([^ \n]+)")
    set(osmesa_soname "${CMAKE_MATCH_1}")
  endif()
endif()
if(NOT osmesa_soname)
  message(FATAL_ERROR "cannot read the soname of ${osmesa_file} (objdump: '${CMAKE_OBJDUMP}')")
endif()
message(STATUS "OSMesa, loaded at run time: ${osmesa_soname}")
target_include_directories(nudge_render PRIVATE ${OSMESA_INCLUDE_DIRS})
target_compile_definitions(nudge_render PRIVATE NUDGE_OSMESA_LIBRARY="${osmesa_soname}")
