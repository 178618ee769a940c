add_executable(solve main.cpp)
target_link_libraries(solve PRIVATE lagat_mapf CLI11::CLI11)
