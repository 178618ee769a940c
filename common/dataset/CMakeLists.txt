# lagat_dataset: the HDF5 trajectory store (pack, merge, inspect, crash-safe
# append) and the training data loader. Torch-free.
add_library(lagat_dataset
  src/inspect.cpp src/loader.cpp src/pack.cpp src/store.cpp src/synthetic.cpp
  src/trajectory_data.cpp)
target_include_directories(lagat_dataset PUBLIC include)
target_link_libraries(lagat_dataset PUBLIC lagat_obs TBB::tbb PRIVATE lagat_h5)

# Provenance written into every file: the source commit, refreshed at every build
# (generated header, rewritten only when the commit changes), and the version.
set(LAGAT_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(lagat_source_commit
  COMMAND ${CMAKE_COMMAND} -DOUT=${LAGAT_GENERATED}/lagat_source_commit.h -DSRC=${CMAKE_CURRENT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/source_commit.cmake
  BYPRODUCTS ${LAGAT_GENERATED}/lagat_source_commit.h
  COMMENT "lagat_dataset: recording the source commit")
add_dependencies(lagat_dataset lagat_source_commit)
target_include_directories(lagat_dataset PRIVATE ${LAGAT_GENERATED})
set(LAGAT_DATASET_VERSION "${PROJECT_VERSION}")
if(LAGAT_DATASET_VERSION STREQUAL "")
  set(LAGAT_DATASET_VERSION "unknown")
endif()
set_source_files_properties(src/store.cpp PROPERTIES COMPILE_DEFINITIONS "LAGAT_VERSION=\"${LAGAT_DATASET_VERSION}\"")
