# lagat_h5: thin RAII over the HDF5 C API, shared by the trajectory store
# (common/dataset) and the model weights file model.h5 (common/inference).
enable_language(C)  # FindHDF5 probes with a C compiler
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(lagat_h5 src/h5_file.cpp)
target_include_directories(lagat_h5 PUBLIC include ${HDF5_INCLUDE_DIRS})
target_link_libraries(lagat_h5 PUBLIC lagat_util ${HDF5_C_LIBRARIES})
target_compile_definitions(lagat_h5 PUBLIC ${HDF5_DEFINITIONS})
