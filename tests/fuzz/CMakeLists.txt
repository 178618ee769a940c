# libFuzzer targets, one per reader of outside files (docs/reliability.md).
# Configured only with -DLAGAT_FUZZ=ON and clang (see the top-level CMakeLists):
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DLAGAT_FUZZ=ON
#   cmake --build build-fuzz --target lagat_fuzzers
# ctest -L fuzz runs each on its seed corpus for LAGAT_FUZZ_SMOKE_SECONDS;
# bench/fuzz.sh runs them for longer and prints a table.
set(LAGAT_FUZZ_SMOKE_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under ctest -L fuzz")
set(LAGAT_FUZZ_TARGETS movingai_map pogema_map scen result tables model_json store seed_prior)
# (the ordinary builds run every committed input through the same checks:
# unit_fuzz_inputs in tests/CMakeLists.txt)
set(lib_movingai_map lagat_mapf)
set(lib_pogema_map lagat_mapf)
set(lib_scen lagat_gen)
set(lib_result lagat_gen)
set(lib_tables lagat_mapf)
set(lib_model_json lagat_model_spec)
set(lib_store lagat_dataset)
set(lib_seed_prior lagat_selector)

add_custom_target(lagat_fuzzers)
foreach(t ${LAGAT_FUZZ_TARGETS})
  add_executable(fuzz_${t} ${t}_fuzz.cpp)
  target_link_libraries(fuzz_${t} PRIVATE ${lib_${t}})
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  add_dependencies(lagat_fuzzers fuzz_${t})
  # The smoke run: the committed seeds, new inputs into a scratch corpus; a
  # finding fails the test and leaves crash-* in the work folder.
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${t})
  add_test(NAME fuzz_${t}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:fuzz_${t}> ${work}
                   ${LAGAT_FUZZ_SMOKE_SECONDS})
  set_tests_properties(fuzz_${t} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
