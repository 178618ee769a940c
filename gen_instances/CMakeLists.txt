add_executable(gen_instances main.cpp)
target_link_libraries(gen_instances PRIVATE lagat_gen lagat_render CLI11::CLI11)
