# solve: LaGAT and baselines (lagat_guidance); the model modes run MAGAT* through
# lagat_inference (Eigen, torch-free). --backend torch loads the libtorch backend
# plugin (liblagat_torch.so, common/model) when it is asked for: solve itself never
# maps libtorch.
add_executable(solve main.cpp)
target_link_libraries(solve PRIVATE lagat_cli lagat_batch lagat_guidance lagat_inference lagat_gen lagat_render lagat_mapf CLI11::CLI11)
if(TARGET lagat_torch)
  add_dependencies(solve lagat_torch)
endif()
