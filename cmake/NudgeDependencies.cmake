# Every dependency comes from a Debian package (tools/packages.txt lists them).
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Bullet: Debian installs a float and a double build side by side. find_package(Bullet),
# bullet.pc and BulletConfig.cmake all give the float build; only bullet-float64.pc gives
# the double build together with -DBT_USE_DOUBLE_PRECISION. Mixing the two links silently
# and gives wrong answers, so nothing else may be used to find Bullet
# (tests/collision/bullet_precision_test.cpp catches a mismatch).
pkg_check_modules(BULLET_F64 REQUIRED IMPORTED_TARGET bullet-float64)

if(NUDGE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(fcl 0.7 REQUIRED)
endif()

# OpenCASCADE (Debian's libocct-*-dev 7.6): the STEP/IGES reader in core/scene/step_reader.cpp
# and the STEP writer of the bundled gearbox (tools/step); nudge_occt_read and nudge_occt_write
# name what each links, and only those two targets link them. The libraries are found one by
# one rather than through OpenCASCADEConfig.cmake: its targets name every OCCT module's
# link dependencies (TBB's, FreeImage's, Tcl's development files), which none of these need.
find_path(NUDGE_OCCT_INCLUDE_DIR Standard_Version.hxx PATH_SUFFIXES opencascade REQUIRED)
set(nudge_occt_read_libraries TKXDESTEP TKXDEIGES TKXCAF TKLCAF TKCAF TKSTEP TKIGES TKXSBase
    TKMesh TKShHealing TKTopAlgo TKBRep TKGeomBase TKG3d TKMath TKernel)
set(nudge_occt_write_libraries TKPrim TKBO TKBool TKSTEPAttr TKSTEPBase)
foreach(library IN LISTS nudge_occt_read_libraries nudge_occt_write_libraries)
  find_library(NUDGE_OCCT_${library} ${library} REQUIRED)
endforeach()
add_library(nudge_occt_read INTERFACE)
target_include_directories(nudge_occt_read SYSTEM INTERFACE ${NUDGE_OCCT_INCLUDE_DIR})
foreach(library IN LISTS nudge_occt_read_libraries)
  target_link_libraries(nudge_occt_read INTERFACE ${NUDGE_OCCT_${library}})
endforeach()
add_library(nudge_occt_write INTERFACE)
target_link_libraries(nudge_occt_write INTERFACE nudge_occt_read)
foreach(library IN LISTS nudge_occt_write_libraries)
  target_link_libraries(nudge_occt_write INTERFACE ${NUDGE_OCCT_${library}})
endforeach()
