add_library(lagat_refine
  src/collision_table.cpp src/lns.cpp src/neighborhood.cpp src/paths.cpp src/prioritized.cpp
  src/refiner.cpp src/sipp.cpp)
target_include_directories(lagat_refine PUBLIC include)
target_link_libraries(lagat_refine PUBLIC lagat_mapf lagat_util Threads::Threads)
