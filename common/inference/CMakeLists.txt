# lagat_inference: MAGAT* inference without torch (docs/model.md): model.h5
# weights, the Eigen forward pass, and lagat::Policy with its pluggable backend
# (Eigen here; libtorch's in common/model). solve's LaGAT needs only this.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(lagat_inference src/eigen_magat.cpp src/model_weights.cpp src/open_policy.cpp
            src/policy.cpp)
target_include_directories(lagat_inference PUBLIC include)
target_link_libraries(lagat_inference PUBLIC lagat_model_spec lagat_obs lagat_util
                      PRIVATE lagat_h5 Eigen3::Eigen TBB::tbb ${CMAKE_DL_LIBS})
set_source_files_properties(src/eigen_magat.cpp PROPERTIES COMPILE_OPTIONS "${LAGAT_KERNEL_FLAGS}")
