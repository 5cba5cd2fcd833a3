# The pkg-config dependencies as imported targets (flexhex::gmp, flexhex::clp, flexhex::cbc),
# for the build (CMakeLists.txt) and for the installed flexhexConfig.cmake, which includes this
# file after find_dependency(PkgConfig). Every dependency is a Debian package
# (scripts/setup.sh installs them).
find_package(PkgConfig REQUIRED)

if(NOT TARGET flexhex::gmp)
  pkg_check_modules(FLEXHEX_GMPXX REQUIRED IMPORTED_TARGET gmpxx gmp)
  add_library(flexhex::gmp INTERFACE IMPORTED)
  target_link_libraries(flexhex::gmp INTERFACE PkgConfig::FLEXHEX_GMPXX)
endif()

if(NOT TARGET flexhex::clp)
  pkg_check_modules(FLEXHEX_CLP REQUIRED IMPORTED_TARGET clp)
  add_library(flexhex::clp INTERFACE IMPORTED)
  target_link_libraries(flexhex::clp INTERFACE PkgConfig::FLEXHEX_CLP)
endif()

if(NOT TARGET flexhex::cbc)
  pkg_check_modules(FLEXHEX_CBC REQUIRED IMPORTED_TARGET cbc osi-clp)
  add_library(flexhex::cbc INTERFACE IMPORTED)
  target_link_libraries(flexhex::cbc INTERFACE PkgConfig::FLEXHEX_CBC)
endif()
