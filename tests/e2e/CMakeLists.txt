# The whole pipeline on a tiny profile (needs the torch stages).
if(TARGET train AND TARGET finetune)
  add_test(NAME e2e_pipeline
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                   ${CMAKE_CURRENT_BINARY_DIR}/pipeline_work)
  set_tests_properties(e2e_pipeline PROPERTIES LABELS e2e TIMEOUT 1200)
endif()
# Onboarding two maps of one's own with PROFILE=smoke from the shipped model.
if(TARGET finetune)
  add_test(NAME e2e_onboarding
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/onboarding.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${CMAKE_CURRENT_BINARY_DIR}/onboarding_work)
  set_tests_properties(e2e_onboarding PROPERTIES LABELS e2e TIMEOUT 900)
endif()
