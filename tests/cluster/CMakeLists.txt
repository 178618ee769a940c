# The pipeline on a real one-node Slurm cluster (label cluster; skipped, exit 77, where
# the daemons cannot start). Needs the torch stages.
if(TARGET train AND TARGET finetune)
  add_test(NAME slurm_pipeline
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${CMAKE_CURRENT_BINARY_DIR}/slurm_work)
  set_tests_properties(slurm_pipeline PROPERTIES LABELS cluster TIMEOUT 600 SKIP_RETURN_CODE 77
                                                 PROCESSORS 2)
endif()
# The job graph of a dry run needs no Slurm at all.
add_test(NAME slurm_dry_run
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dry_run_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_dry_run PROPERTIES LABELS unit TIMEOUT 120)
