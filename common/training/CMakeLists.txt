# lagat_training: the train stage's loop over the dataset loader (torch; built
# only when lagat_model is, i.e. when libtorch was found).
if(NOT TARGET lagat_model OR NOT TARGET lagat_dataset OR NOT TARGET lagat_guidance)
  message(STATUS "lagat_training: skipped (needs lagat_model and lagat_dataset)")
  return()
endif()
add_library(lagat_training
  src/checkpoint.cpp src/dagger.cpp src/train_log.cpp src/train_options.cpp src/train_step.cpp
  src/trainer.cpp)
target_include_directories(lagat_training PUBLIC include)
target_link_libraries(lagat_training PUBLIC lagat_model lagat_dataset lagat_guidance lagat_search
                      lagat_cli_checks)

# DAgger round benchmark (bench/dagger_bench.cpp), built with the library it measures.
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/dagger_bench.cpp)
  add_executable(dagger_bench ${PROJECT_SOURCE_DIR}/bench/dagger_bench.cpp)
  target_link_libraries(dagger_bench PRIVATE lagat_training CLI11::CLI11)
endif()
