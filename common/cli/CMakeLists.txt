# The flags expert and solve share (header-only, CLI11).
add_library(lagat_cli INTERFACE)
target_include_directories(lagat_cli INTERFACE include)
target_link_libraries(lagat_cli INTERFACE lagat_batch CLI11::CLI11)
