add_executable(train main.cpp)
target_link_libraries(train PRIVATE lagat_util)
