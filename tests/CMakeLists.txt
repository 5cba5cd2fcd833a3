find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB FLEXHEX_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(flexhex_unit_tests ${FLEXHEX_UNIT_TESTS})
target_link_libraries(flexhex_unit_tests PRIVATE flexhex::flexhex flexhex_warnings GTest::gtest_main)
target_include_directories(flexhex_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(flexhex_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

file(GLOB FLEXHEX_DATA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/*.cpp)
if(FLEXHEX_DATA_TESTS)
  add_executable(flexhex_data_tests ${FLEXHEX_DATA_TESTS})
  target_link_libraries(flexhex_data_tests PRIVATE flexhex::flexhex flexhex_warnings GTest::gtest_main)
  target_include_directories(flexhex_data_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(flexhex_data_tests PRIVATE FLEXHEX_DATA_DIR="${FLEXHEX_DATA_DIR}")
  gtest_discover_tests(flexhex_data_tests PROPERTIES LABELS data DISCOVERY_TIMEOUT 60
    TEST_FILTER "-*Fine*:*Coarse*:*Slow*")
  # The finest and the sub-1 quantization targets: dataset-wide and slower, ctest -L slow.
  gtest_discover_tests(flexhex_data_tests TEST_PREFIX "slow." PROPERTIES LABELS slow
    DISCOVERY_TIMEOUT 60 TEST_FILTER "*Fine*:*Coarse*:*Slow*")
endif()

# `flexhex info --json` against the independent Python checker, one test per shared file.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND AND FLEXHEX_BUILD_CLI AND EXISTS ${FLEXHEX_DATA_DIR}/samples)
  file(GLOB FLEXHEX_REFERENCE_INPUTS ${FLEXHEX_DATA_DIR}/samples/*/*.hexex ${FLEXHEX_DATA_DIR}/plain/*.hexex)
  foreach(input ${FLEXHEX_REFERENCE_INPUTS})
    file(RELATIVE_PATH rel ${FLEXHEX_DATA_DIR} ${input})
    add_test(NAME reference.info.${rel}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/compare_info.py
              $<TARGET_FILE:flexhex_cli> ${input})
    set_tests_properties(reference.info.${rel} PROPERTIES LABELS "data;reference" TIMEOUT 300)
  endforeach()
endif()

# scripts/perturb_hexex.py + `flexhex sanitize` end to end on a few samples (issue #9).
if(Python3_FOUND AND FLEXHEX_BUILD_CLI AND EXISTS ${FLEXHEX_DATA_DIR}/samples)
  foreach(rel hexme/s01c_cube.hexex hexme/s02c_prism.hexex scf/fanpart.hexex hexalab/2019_double-torus.hexex)
    add_test(NAME sanitize_cli.${rel}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_sanitize_cli.py
              $<TARGET_FILE:flexhex_cli> ${FLEXHEX_DATA_DIR}/samples/${rel})
    set_tests_properties(sanitize_cli.${rel} PROPERTIES LABELS data TIMEOUT 300)
  endforeach()
endif()

# `hexmesh` output in its VTK formats read back by meshio (python3-meshio, scripts/setup.sh);
# the interpreter found first may lack it (pyenv), so the system one is tried too.
if(FLEXHEX_BUILD_CLI)
  set(FLEXHEX_MESHIO_PYTHON "")
  foreach(py ${Python3_EXECUTABLE} /usr/bin/python3)
    if(NOT FLEXHEX_MESHIO_PYTHON AND EXISTS ${py})
      execute_process(COMMAND ${py} -c "import meshio, numpy" RESULT_VARIABLE rc
                      OUTPUT_QUIET ERROR_QUIET)
      if(rc EQUAL 0)
        set(FLEXHEX_MESHIO_PYTHON ${py})
      endif()
    endif()
  endforeach()
  if(FLEXHEX_MESHIO_PYTHON)
    add_test(NAME cli.hexmesh_formats_meshio
      COMMAND ${FLEXHEX_MESHIO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_hexmesh_formats.py
              $<TARGET_FILE:flexhex_cli>)
    set_tests_properties(cli.hexmesh_formats_meshio PROPERTIES LABELS unit TIMEOUT 300
      SKIP_RETURN_CODE 77)
  else()
    message(STATUS "meshio not found: cli.hexmesh_formats_meshio not added (apt install python3-meshio)")
  endif()
endif()

# scripts/plot_results.py on a tiny CSV it writes (python3-matplotlib, scripts/setup.sh); as for
# meshio, the interpreter found first may lack it, so the system one is tried too.
set(FLEXHEX_PLOT_PYTHON "")
foreach(py ${Python3_EXECUTABLE} /usr/bin/python3)
  if(NOT FLEXHEX_PLOT_PYTHON AND EXISTS ${py})
    execute_process(COMMAND ${py} -c "import matplotlib" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(FLEXHEX_PLOT_PYTHON ${py})
    endif()
  endif()
endforeach()
if(FLEXHEX_PLOT_PYTHON)
  add_test(NAME scripts.plot_results
    COMMAND ${FLEXHEX_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_plot_results.py)
  set_tests_properties(scripts.plot_results PROPERTIES LABELS unit TIMEOUT 300 SKIP_RETURN_CODE 77)
else()
  message(STATUS "matplotlib not found: scripts.plot_results not added (apt install python3-matplotlib)")
endif()

# Compile-fail test: indexing an id-indexed array with the wrong id kind must not compile.
try_compile(FLEXHEX_WRONG_ID_COMPILES
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/wrong_id_kind.cpp
  CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=${PROJECT_SOURCE_DIR}/include"
  CXX_STANDARD 20)
add_test(NAME compile_fail.wrong_id_kind
  COMMAND ${CMAKE_COMMAND} -E echo "wrong id kind compiles: ${FLEXHEX_WRONG_ID_COMPILES}")
set_tests_properties(compile_fail.wrong_id_kind PROPERTIES LABELS unit
  FAIL_REGULAR_EXPRESSION "compiles: TRUE")
# The per-arc quantization: indexed by an ArcId it compiles, by a raw integer it must not.
try_compile(FLEXHEX_QUANTIZATION_BY_ARC_COMPILES
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/quantization_index.cpp
  CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=${PROJECT_SOURCE_DIR}/include"
  CXX_STANDARD 20)
try_compile(FLEXHEX_QUANTIZATION_RAW_COMPILES
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/quantization_index.cpp
  CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=${PROJECT_SOURCE_DIR}/include"
  COMPILE_DEFINITIONS -DFLEXHEX_RAW_INDEX
  CXX_STANDARD 20)
add_test(NAME compile_fail.quantization_raw_index
  COMMAND ${CMAKE_COMMAND} -E echo
    "by ArcId: ${FLEXHEX_QUANTIZATION_BY_ARC_COMPILES}; by raw index: ${FLEXHEX_QUANTIZATION_RAW_COMPILES}")
set_tests_properties(compile_fail.quantization_raw_index PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "by ArcId: TRUE; by raw index: FALSE")

# CLI-level checks: bad options, limits and messages, by exit code (tests/cli/).
if(FLEXHEX_BUILD_CLI)
  add_test(NAME cli.exit_codes
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_exit_codes.sh $<TARGET_FILE:flexhex_cli>)
  set_tests_properties(cli.exit_codes PROPERTIES LABELS unit TIMEOUT 300)
  # bench --shard through GNU parallel and --merge against the whole grid (generated inputs).
  add_test(NAME cli.bench_shards
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_shards.sh $<TARGET_FILE:flexhex_cli>)
  set_tests_properties(cli.bench_shards PROPERTIES LABELS unit TIMEOUT 120)
  if(Python3_FOUND)
    # Every option in `flexhex CMD --help` is in README's commands table and vice versa.
    add_test(NAME cli.readme_options
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_readme_options.py
              $<TARGET_FILE:flexhex_cli> ${PROJECT_SOURCE_DIR}/README.md)
    set_tests_properties(cli.readme_options PROPERTIES LABELS unit TIMEOUT 60)
    # Every numeric option in every command's --help refuses nan, inf and -inf (exit 1).
    add_test(NAME cli.nonfinite_options
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_nonfinite_options.py
              $<TARGET_FILE:flexhex_cli>)
    set_tests_properties(cli.nonfinite_options PROPERTIES LABELS unit TIMEOUT 120)
    # Damaged generated maps (parameters, floats, walls, indices, charts, vertices) end in a
    # clear refusal naming the file or in a written mesh: never a signal or an internal error.
    add_test(NAME cli.mutated_inputs
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_mutated_inputs.py
              $<TARGET_FILE:flexhex_cli> --seeds 102)
    set_tests_properties(cli.mutated_inputs PROPERTIES LABELS unit TIMEOUT 300)
    # hexmesh --block-structured on a generated prism, checked from the written files.
    add_test(NAME cli.block_structured
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_block_structured_cli.py
              $<TARGET_FILE:flexhex_cli>)
    set_tests_properties(cli.block_structured PROPERTIES LABELS unit TIMEOUT 300)
  endif()
endif()

# The Python module (python/) through pytest (tests/python/), from the build tree.
if(TARGET flexhex_python)
  execute_process(COMMAND ${FLEXHEX_PYTHON_EXECUTABLE} -c "import pytest, numpy"
                  RESULT_VARIABLE FLEXHEX_PYTEST_RC OUTPUT_QUIET ERROR_QUIET)
  if(FLEXHEX_PYTEST_RC EQUAL 0)
    add_test(NAME python.bindings
      COMMAND ${FLEXHEX_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
              ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set(FLEXHEX_PYTEST_ENV "PYTHONPATH=$<TARGET_FILE_DIR:flexhex_python>")
    if(FLEXHEX_BUILD_CLI)  # the report is compared with `flexhex hexmesh --json`
      list(APPEND FLEXHEX_PYTEST_ENV "FLEXHEX_CLI=$<TARGET_FILE:flexhex_cli>")
    endif()
    set_tests_properties(python.bindings PROPERTIES LABELS python TIMEOUT 600
      ENVIRONMENT "${FLEXHEX_PYTEST_ENV}")
  else()
    message(STATUS "pytest or numpy missing for ${FLEXHEX_PYTHON_EXECUTABLE}: python.bindings not "
                   "added (apt install python3-pytest python3-numpy)")
  endif()
endif()
