# Reliability (docs/reliability.md): the bad-input matrix over every stage's CLI
# (label unit, so the sanitizer build runs it too) and kill -9 at random moments
# in every long-running stage (label reliability, like disk_full; needs python3 for the table
# comparisons).
add_test(NAME bad_input_matrix
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${CMAKE_CURRENT_BINARY_DIR}/bad_inputs_work)
set_tests_properties(bad_input_matrix PROPERTIES LABELS unit TIMEOUT 900)
add_test(NAME kill9_anywhere
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill9.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                 ${CMAKE_CURRENT_BINARY_DIR}/kill9_work)
set_tests_properties(kill9_anywhere PROPERTIES LABELS reliability TIMEOUT 1800)
# Outputs on a full file system (a 16 MiB tmpfs; skipped where it cannot be mounted).
add_test(NAME disk_full
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disk_full.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                 ${CMAKE_CURRENT_BINARY_DIR}/disk_full_work)
set_tests_properties(disk_full PROPERTIES LABELS reliability TIMEOUT 600 SKIP_RETURN_CODE 77)
# expert and solve --jobs 2 on 500 small instances under the documented ulimit -v
# (label load: minutes; scripts/test.sh leaves it out, run it with ctest -L load).
add_test(NAME load_500
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/load.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                 ${PROJECT_SOURCE_DIR}/models ${CMAKE_CURRENT_BINARY_DIR}/load_work 500)
set_tests_properties(load_500 PROPERTIES LABELS load TIMEOUT 1800)
