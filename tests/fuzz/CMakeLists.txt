# libFuzzer target for the .hexex reader (FLEXHEX_BUILD_FUZZ=ON, clang only).
# scripts/fuzz.sh configures build-fuzz, builds fuzz_hexex_reader and runs it on tests/fuzz/corpus.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FLEXHEX_BUILD_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(FLEXHEX_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)

# The reader's own sources, compiled again with coverage instrumentation and sanitizers (the main
# library target stays uninstrumented, and unrelated work in progress elsewhere in src/ cannot
# break the fuzz build).
add_library(flexhex_fuzz_reader STATIC
  ${PROJECT_SOURCE_DIR}/src/core/common_denominator.cpp
  ${PROJECT_SOURCE_DIR}/src/core/coprime_test.cpp
  ${PROJECT_SOURCE_DIR}/src/core/dyadic.cpp
  ${PROJECT_SOURCE_DIR}/src/core/error.cpp
  ${PROJECT_SOURCE_DIR}/src/core/format.cpp
  ${PROJECT_SOURCE_DIR}/src/core/rational.cpp
  ${PROJECT_SOURCE_DIR}/src/core/wide_int.cpp
  ${PROJECT_SOURCE_DIR}/src/io/hexex_parse.cpp
  ${PROJECT_SOURCE_DIR}/src/io/hexex_reader.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/coordinate_scale.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/packed_common.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/param_store.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/param_volume.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/seamless_map.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/tet_mesh.cpp)
target_include_directories(flexhex_fuzz_reader PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_features(flexhex_fuzz_reader PUBLIC cxx_std_20)
target_compile_options(flexhex_fuzz_reader PRIVATE -fsanitize=fuzzer-no-link
                       ${FLEXHEX_FUZZ_SANITIZERS})
target_link_libraries(flexhex_fuzz_reader PUBLIC flexhex::gmp PRIVATE flexhex_warnings)

add_executable(fuzz_hexex_reader fuzz_hexex_reader.cpp)
target_compile_options(fuzz_hexex_reader PRIVATE -fsanitize=fuzzer ${FLEXHEX_FUZZ_SANITIZERS})
target_link_options(fuzz_hexex_reader PRIVATE -fsanitize=fuzzer ${FLEXHEX_FUZZ_SANITIZERS})
target_link_libraries(fuzz_hexex_reader PRIVATE flexhex_fuzz_reader flexhex_warnings)
