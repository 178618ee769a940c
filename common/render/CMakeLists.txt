# Pictures: a map with an instance's starts and goals, and a solution as an animated
# SVG (self-contained: no scripts or fonts fetched). Torch-free.
add_library(lagat_render src/svg.cpp)
target_include_directories(lagat_render PUBLIC include)
target_link_libraries(lagat_render PUBLIC lagat_mapf)
