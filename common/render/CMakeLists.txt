# What a user sees of an instance or a result: pictures (a map with an instance's
# starts and goals, a solution as an animated SVG, self-contained: no scripts or
# fonts fetched) and the check verdict of a result file. Torch-free.
add_library(lagat_render src/result_report.cpp src/svg.cpp)
target_include_directories(lagat_render PUBLIC include)
target_link_libraries(lagat_render PUBLIC lagat_mapf PRIVATE lagat_gen lagat_util)
