cmake_minimum_required(VERSION 3.25)
project(flexhex VERSION 0.1.0 DESCRIPTION "Volume quantization with flexible singularities"
        LANGUAGES CXX)

set(FLEXHEX_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(FLEXHEX_TOP_LEVEL ON)
endif()

option(FLEXHEX_BUILD_CLI "Build the flexhex command-line tool" ${FLEXHEX_TOP_LEVEL})
option(FLEXHEX_BUILD_TESTS "Build the test suite" ${FLEXHEX_TOP_LEVEL})
option(FLEXHEX_BUILD_BENCH "Build the Google Benchmark programs" ${FLEXHEX_TOP_LEVEL})
# Python bindings (python/): on when Debian's pybind11-dev is installed.
find_path(FLEXHEX_PYBIND11_INCLUDE pybind11/pybind11.h)
set(FLEXHEX_PYTHON_DEFAULT OFF)
if(FLEXHEX_PYBIND11_INCLUDE)
  set(FLEXHEX_PYTHON_DEFAULT ON)
endif()
option(FLEXHEX_BUILD_PYTHON "Build the Python module flexhex (pybind11)" ${FLEXHEX_PYTHON_DEFAULT})
option(FLEXHEX_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(FLEXHEX_WERROR "Treat warnings as errors" OFF)
option(FLEXHEX_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
set(FLEXHEX_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data"
    CACHE PATH "Shared test data (samples/, plain/); tests that need it skip when it is absent")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Rebuilds in several work trees share one compiler cache when ccache is installed.
find_program(FLEXHEX_CCACHE ccache)
if(FLEXHEX_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${FLEXHEX_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(FlexhexWarnings)
include(FlexhexDependencies)
# The same versions as find_dependency in cmake/flexhexConfig.cmake.in.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

# ---- library ----------------------------------------------------------------
file(GLOB_RECURSE FLEXHEX_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
add_library(flexhex ${FLEXHEX_SOURCES})
add_library(flexhex::flexhex ALIAS flexhex)
target_include_directories(flexhex PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                          $<INSTALL_INTERFACE:include>)
target_compile_features(flexhex PUBLIC cxx_std_20)
# nlohmann_json is public: the job's reports (pipeline/report.hpp) are JSON values.
target_link_libraries(flexhex
  PUBLIC flexhex::gmp Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:flexhex_warnings> flexhex::clp flexhex::cbc)

# The Python module is a shared object that links the static library in.
if(FLEXHEX_BUILD_PYTHON)
  set_target_properties(flexhex PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

# ---- command line -------------------------------------------------------------
if(FLEXHEX_BUILD_CLI)
  add_subdirectory(cli)
endif()

# ---- Python bindings -------------------------------------------------------------
if(FLEXHEX_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# ---- tests / benchmarks / fuzzing -----------------------------------------------
if(FLEXHEX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FLEXHEX_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FLEXHEX_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# ---- install / package config -------------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS flexhex EXPORT flexhexTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT flexhexTargets NAMESPACE flexhex:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flexhex)
configure_package_config_file(cmake/flexhexConfig.cmake.in
  ${PROJECT_BINARY_DIR}/flexhexConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flexhex)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/flexhexConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/flexhexConfig.cmake ${PROJECT_BINARY_DIR}/flexhexConfigVersion.cmake
        cmake/FlexhexDependencies.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flexhex)
