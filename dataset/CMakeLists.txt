add_executable(dataset main.cpp)
target_link_libraries(dataset PRIVATE lagat_dataset lagat_selector lagat_guidance lagat_util lagat_cli_checks)

# Loader throughput benchmark (prints a table; not a test).
add_executable(loader_bench ${CMAKE_CURRENT_SOURCE_DIR}/../bench/loader_bench.cpp)
target_link_libraries(loader_bench PRIVATE lagat_dataset CLI11::CLI11)
