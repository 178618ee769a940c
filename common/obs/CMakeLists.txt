# lagat_obs: the observation builder, communication graph and action labels that
# training, DAgger and LaGAT inference all share (torch-free).
add_library(lagat_obs src/comm_graph.cpp src/encoder_cache.cpp src/observation.cpp)
target_include_directories(lagat_obs PUBLIC include)
target_link_libraries(lagat_obs PUBLIC lagat_mapf)
# EncoderCache's fingerprints: xxHash's XXH3, used header-only (libxxhash-dev).
find_path(XXHASH_INCLUDE_DIR xxhash.h REQUIRED)
target_include_directories(lagat_obs PRIVATE ${XXHASH_INCLUDE_DIR})
