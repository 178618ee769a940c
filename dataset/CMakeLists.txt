add_executable(dataset main.cpp)
target_link_libraries(dataset PRIVATE lagat_util)
