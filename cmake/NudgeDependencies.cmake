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
