# The batch mode of expert and solve: one generic runner (batch_runner) and its
# two users.
add_library(lagat_batch src/batch_runner.cpp src/batch_settings.cpp src/shard_merge.cpp
  src/expert_batch.cpp src/solve_batch.cpp)
target_include_directories(lagat_batch PUBLIC include)
target_link_libraries(lagat_batch PUBLIC lagat_search lagat_guidance lagat_mapf lagat_util)
