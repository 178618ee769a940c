add_library(lagat_mapf
  src/dist_table.cpp src/grid.cpp src/instance.cpp src/result_io.cpp src/solution.cpp)
target_include_directories(lagat_mapf PUBLIC include)
target_link_libraries(lagat_mapf PUBLIC lagat_util)
