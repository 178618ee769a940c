# train: pre-training MAGAT* (needs libtorch through lagat_training).
if(TARGET lagat_training)
  add_executable(train main.cpp)
  target_link_libraries(train PRIVATE lagat_training lagat_selector lagat_cli_checks)
else()
  message(STATUS "train: skipped (libtorch not found; set Torch_DIR)")
endif()
