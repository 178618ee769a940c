# solve: LaGAT and baselines (lagat_guidance); the model modes need libtorch
# through lagat_model. Without it, solve still runs lacam / lacam-star / check.
add_executable(solve main.cpp)
target_link_libraries(solve PRIVATE lagat_guidance lagat_gen lagat_mapf CLI11::CLI11)
if(TARGET lagat_model)
  target_link_libraries(solve PRIVATE lagat_model)
  target_compile_definitions(solve PRIVATE LAGAT_HAVE_MODEL=1)
endif()
