add_library(lagat_util
  src/atomic_file.cpp src/csv.cpp src/heap.cpp src/log.cpp src/progress.cpp src/shard.cpp src/stop_signal.cpp
  src/strings.cpp)
target_include_directories(lagat_util PUBLIC include)
target_link_libraries(lagat_util PUBLIC spdlog::spdlog)
