add_library(lagat_refine
  src/bandit.cpp src/collision_table.cpp src/lns.cpp src/neighborhood.cpp src/paths.cpp src/prioritized.cpp src/seed_features.cpp
  src/seed_prior.cpp src/seed_signals.cpp src/shared_incumbent.cpp src/sipp.cpp)
target_include_directories(lagat_refine PUBLIC include)
target_link_libraries(lagat_refine PUBLIC lagat_mapf lagat_util Threads::Threads)

# Refiner throughput benchmark (bench/refine_bench.cpp), built with the library it measures.
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/refine_bench.cpp)
  add_executable(refine_bench ${PROJECT_SOURCE_DIR}/bench/refine_bench.cpp)
  target_link_libraries(refine_bench PRIVATE lagat_refine CLI11::CLI11)
  target_compile_definitions(refine_bench PRIVATE LAGAT_SHARED_DIR="${LAGAT_SHARED_DIR}")
endif()
