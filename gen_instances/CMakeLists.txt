add_executable(gen_instances main.cpp)
target_link_libraries(gen_instances PRIVATE lagat_gen CLI11::CLI11)
