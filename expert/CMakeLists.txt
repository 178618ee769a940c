add_executable(expert main.cpp)
target_link_libraries(expert PRIVATE lagat_cli lagat_batch lagat_gen lagat_search CLI11::CLI11)
