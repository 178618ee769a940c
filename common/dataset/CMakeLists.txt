# lagat_dataset: the HDF5 trajectory store (pack, merge, inspect, crash-safe
# append) and the training data loader. Torch-free.
enable_language(C)  # FindHDF5 probes with a C compiler
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(lagat_dataset
  src/h5_file.cpp src/inspect.cpp src/loader.cpp src/pack.cpp src/store.cpp src/trajectory_data.cpp)
target_include_directories(lagat_dataset PUBLIC include)
target_include_directories(lagat_dataset PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(lagat_dataset PUBLIC lagat_obs TBB::tbb PRIVATE ${HDF5_C_LIBRARIES})
target_compile_definitions(lagat_dataset PRIVATE ${HDF5_DEFINITIONS})

# Provenance written into every file: the source commit at configure time.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE LAGAT_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE LAGAT_GIT_RC)
if(NOT LAGAT_GIT_RC EQUAL 0 OR LAGAT_GIT_COMMIT STREQUAL "")
  set(LAGAT_GIT_COMMIT "unknown")
endif()
set_source_files_properties(src/store.cpp PROPERTIES COMPILE_DEFINITIONS
  "LAGAT_SOURCE_COMMIT=\"${LAGAT_GIT_COMMIT}\";LAGAT_VERSION=\"${PROJECT_VERSION}\"")
