find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per concern: tests/unit/<concern>/*_test.cpp -> unit_<concern>,
# linked with lagat_<concern> (and through it what that library needs).
# Concerns whose library is not built (e.g. model without torch) are skipped.
file(GLOB LAGAT_TEST_DIRS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/unit CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(concern ${LAGAT_TEST_DIRS})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${concern}/*_test.cpp)
  if(NOT srcs OR NOT TARGET lagat_${concern})
    continue()
  endif()
  add_executable(unit_${concern} ${srcs})
  target_include_directories(unit_${concern} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(unit_${concern} PRIVATE lagat_${concern} GTest::gtest GTest::gtest_main Threads::Threads)
  target_compile_definitions(unit_${concern} PRIVATE
    LAGAT_SHARED_DIR="${LAGAT_SHARED_DIR}"
    LAGAT_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  gtest_discover_tests(unit_${concern} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS unit)
endforeach()
# CLI-level tests call the stage binaries: build them first.
foreach(stage gen_instances expert dataset train finetune solve)
  foreach(concern ${LAGAT_TEST_DIRS})
    if(TARGET unit_${concern} AND TARGET ${stage})
      add_dependencies(unit_${concern} ${stage})
    endif()
  endforeach()
endforeach()

# The fuzz targets' checks on every committed fuzz input (seed corpora and past
# findings, tests/fuzz/): the fuzzers themselves need clang (-DLAGAT_FUZZ=ON).
file(GLOB LAGAT_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*_fuzz.cpp)
add_executable(unit_fuzz_inputs ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/inputs_test.cpp ${LAGAT_FUZZ_SOURCES})
target_compile_definitions(unit_fuzz_inputs PRIVATE LAGAT_FUZZ_NO_ENTRY
                           LAGAT_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz")
target_link_libraries(unit_fuzz_inputs PRIVATE lagat_gen lagat_dataset lagat_model_spec lagat_selector GTest::gtest
                      GTest::gtest_main)
gtest_discover_tests(unit_fuzz_inputs DISCOVERY_TIMEOUT 120 PROPERTIES LABELS unit)

# End-to-end tests (label e2e) live in tests/e2e/ and call the stage binaries.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/CMakeLists.txt)
  add_subdirectory(e2e)
endif()

# Bad inputs and kill -9 (tests/reliability/).
add_subdirectory(reliability)

# The Slurm cluster pipeline (label cluster) and its dry run, in tests/cluster/.
add_subdirectory(cluster)

# scripts/report.py (the evaluation report) has its own Python unit tests.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME report_py COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/report_test.py)
  set_tests_properties(report_py PROPERTIES LABELS unit TIMEOUT 120)
  # bench/paired.py (per-instance comparison against the expert) likewise.
  add_test(NAME paired_py COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/paired_test.py)
  set_tests_properties(paired_py PROPERTIES LABELS unit TIMEOUT 120)
  # bench/bench_table.py (bench/solve_bench.sh's tables) likewise.
  add_test(NAME bench_table_py COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/bench_table_test.py)
  set_tests_properties(bench_table_py PROPERTIES LABELS unit TIMEOUT 120)
  # The shared command-line vocabulary, read off every stage's --help (docs/cli.md).
  add_test(NAME cli_vocabulary COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/cli_vocabulary_test.py
                                       ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
  set_tests_properties(cli_vocabulary PROPERTIES LABELS unit TIMEOUT 300)
  # The README's command blocks, run as written (those that take minutes are skipped).
  # (its Python blocks run with the module's interpreter, which has numpy and matplotlib)
  if(LAGAT_PYTHON_EXECUTABLE)
    set(lagat_readme_python ${LAGAT_PYTHON_EXECUTABLE})
  else()
    set(lagat_readme_python ${Python3_EXECUTABLE})
  endif()
  add_test(NAME readme_commands COMMAND ${lagat_readme_python} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/readme_commands_test.py
                                        ${PROJECT_SOURCE_DIR}/README.md ${CMAKE_BINARY_DIR}
                                        ${CMAKE_CURRENT_BINARY_DIR}/readme_work)
  set_tests_properties(readme_commands PROPERTIES LABELS e2e TIMEOUT 900)
  # bench/peers.py (side by side with the public solvers) likewise.
  add_test(NAME peers_py COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/peers_test.py)
  set_tests_properties(peers_py PROPERTIES LABELS unit TIMEOUT 120)
endif()

# The Python module (python/): its pytest suite, and the installed layout (binaries,
# models, module) used from an unrelated folder.
if(TARGET _lagat)
  execute_process(COMMAND ${LAGAT_PYTHON_EXECUTABLE} -c "import pytest" RESULT_VARIABLE lagat_no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(lagat_no_pytest EQUAL 0)
    add_test(NAME python_module
             COMMAND ${LAGAT_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python_module PROPERTIES LABELS python TIMEOUT 600 ENVIRONMENT
                         "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LAGAT_BIN=${CMAKE_BINARY_DIR}/bin")
  else()
    message(STATUS "lagat: no pytest for ${LAGAT_PYTHON_EXECUTABLE} (python3-pytest): the python_module test is skipped")
  endif()
  add_test(NAME installed_layout
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/installed_test.sh ${CMAKE_BINARY_DIR}
                   ${LAGAT_PYTHON_EXECUTABLE} ${LAGAT_PYTHON_INSTALL_DIR})
  set_tests_properties(installed_layout PROPERTIES LABELS python TIMEOUT 600)
  add_test(NAME pip_install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_install_test.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR} ${LAGAT_PYTHON_EXECUTABLE})
  set_tests_properties(pip_install PROPERTIES LABELS python TIMEOUT 900 RUN_SERIAL ON)
endif()

# The model tests compare libtorch with the Eigen engine on configurations of a
# real search (built-in layouts, vanilla LaCAM).
if(TARGET unit_model)
  target_link_libraries(unit_model PRIVATE lagat_inference lagat_gen lagat_search)
endif()
# LaGAT with a real MAGAT* (Eigen backend; torch-free) on built-in layouts.
if(TARGET unit_guidance)
  target_link_libraries(unit_guidance PRIVATE lagat_inference lagat_gen)
endif()
# The store tests corrupt files through the HDF5 layer.
if(TARGET unit_dataset)
  target_link_libraries(unit_dataset PRIVATE lagat_h5)
endif()
# The seed-label tests write a file of another kind through the HDF5 layer; the shipped
# priors are checked against the built-in layouts.
if(TARGET unit_selector)
  target_link_libraries(unit_selector PRIVATE lagat_h5 lagat_gen lagat_model_spec)
endif()
