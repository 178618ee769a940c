add_library(lagat_mapf
  src/action.cpp src/dist_table.cpp src/grid.cpp src/instance.cpp src/instance_index.cpp src/result_io.cpp
  src/solution.cpp)
target_include_directories(lagat_mapf PUBLIC include)
target_link_libraries(lagat_mapf PUBLIC lagat_util)
