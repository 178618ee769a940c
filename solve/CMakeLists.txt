# solve: LaGAT and baselines (lagat_guidance); the model modes run MAGAT* through
# lagat_inference (Eigen, torch-free). With libtorch, --backend torch too.
add_executable(solve main.cpp)
target_link_libraries(solve PRIVATE lagat_cli lagat_batch lagat_guidance lagat_inference lagat_gen lagat_render lagat_mapf CLI11::CLI11)
if(TARGET lagat_model)
  target_link_libraries(solve PRIVATE lagat_model)
  target_compile_definitions(solve PRIVATE LAGAT_HAVE_TORCH=1)
endif()
