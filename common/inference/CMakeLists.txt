# lagat_inference: MAGAT* inference without torch (docs/model.md): model.h5
# weights, the Eigen forward pass, and lagat::Policy with its pluggable backend
# (Eigen here; libtorch's in common/model). solve's LaGAT needs only this.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(lagat_inference src/eigen_magat.cpp src/model_weights.cpp src/policy.cpp)
target_include_directories(lagat_inference PUBLIC include)
target_link_libraries(lagat_inference PUBLIC lagat_model_spec lagat_obs lagat_util
                      PRIVATE lagat_h5 Eigen3::Eigen TBB::tbb)
# Eigen's kernels are chosen at compile time: without -march the GEMMs run SSE2
# (3.5x slower here than AVX-512). Only the Eigen translation unit gets the flag
# (Eigen is used nowhere else), so LAGAT_NATIVE=OFF gives binaries for any x86-64.
option(LAGAT_NATIVE "Compile the Eigen inference kernels for this machine's CPU (-march=native)" ON)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native LAGAT_HAS_MARCH_NATIVE)
# GCC 12 warns inside its own avx512fintrin.h (_mm512_undefined_ps reads as an
# uninitialised value, GCC bug 105593): a false positive, muted for this file only.
set(LAGAT_EIGEN_FLAGS -Wno-maybe-uninitialized)
if(LAGAT_NATIVE AND LAGAT_HAS_MARCH_NATIVE)
  list(APPEND LAGAT_EIGEN_FLAGS -march=native)
endif()
set_source_files_properties(src/eigen_magat.cpp PROPERTIES COMPILE_OPTIONS "${LAGAT_EIGEN_FLAGS}")
