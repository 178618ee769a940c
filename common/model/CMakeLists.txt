# lagat_model: MAGAT* in libtorch (the only common library that includes torch):
# training, model.pt, and the torch inference backend (--backend torch, CUDA).
# Uses the libtorch that find_package(Torch) finds: Debian's CPU build by default,
# a CUDA one with -DTorch_DIR=<prefix>/share/cmake/Torch. Without torch the
# library (and train, finetune) is skipped; solve keeps LaGAT through Eigen.
if(NOT LAGAT_WITH_TORCH)
  message(STATUS "lagat_model: LAGAT_WITH_TORCH=OFF; skipping the libtorch model (and train, finetune)")
  return()
endif()
find_package(Torch QUIET)
if(NOT Torch_FOUND)
  message(STATUS "lagat_model: libtorch not found (set Torch_DIR); skipping the model library")
  return()
endif()
# Imported targets are directory-scoped; tests and stages elsewhere link them too.
get_directory_property(LAGAT_TORCH_TARGETS IMPORTED_TARGETS)
foreach(t ${LAGAT_TORCH_TARGETS})
  get_target_property(is_global ${t} IMPORTED_GLOBAL)
  if(NOT is_global)
    set_target_properties(${t} PROPERTIES IMPORTED_GLOBAL TRUE)
  endif()
endforeach()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(lagat_model src/magat.cpp src/edge_attention.cpp src/model_io.cpp src/torch_backend.cpp)
target_include_directories(lagat_model PUBLIC include)
target_link_libraries(lagat_model PUBLIC lagat_model_spec lagat_inference ${TORCH_LIBRARIES}
                      PRIVATE Eigen3::Eigen)
# The fused attention kernel is Eigen code: compiled for this CPU, without the
# precompiled torch header (built without -march, it would not match).
set_source_files_properties(src/edge_attention.cpp PROPERTIES COMPILE_OPTIONS "${LAGAT_KERNEL_FLAGS}"
                            SKIP_PRECOMPILE_HEADERS ON)
# Torch's flags (e.g. the C++11 ABI define) must reach every user of the headers.
separate_arguments(LAGAT_TORCH_FLAGS UNIX_COMMAND "${TORCH_CXX_FLAGS}")
target_compile_options(lagat_model PUBLIC ${LAGAT_TORCH_FLAGS})
# torch/nn.h costs ~30 s per file: precompile it once for the torch sources.
target_precompile_headers(lagat_model PRIVATE <torch/nn.h> <torch/serialize.h>)
message(STATUS "lagat_model: libtorch ${Torch_VERSION} from ${Torch_DIR}")

# liblagat_torch.so: --backend torch for solve, loaded only when asked for
# (open_policy.cpp), so that solve itself does not map libtorch. Built into
# build/lib/lagat/ and installed into PREFIX/lib/lagat/: beside the binary's ../lib/lagat.
add_library(lagat_torch MODULE src/torch_plugin.cpp)
target_link_libraries(lagat_torch PRIVATE lagat_model)
set_target_properties(lagat_torch PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/lagat)
# The lagat libraries inside the plugin stay its own (not exported to solve's).
target_link_options(lagat_torch PRIVATE -Wl,--exclude-libs,ALL)
lagat_make_pic(lagat_model)
include(GNUInstallDirs)
install(TARGETS lagat_torch LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/lagat)

# Inference benchmark (bench/model_bench.cpp), built with the library it measures.
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/model_bench.cpp)
  add_executable(model_bench ${PROJECT_SOURCE_DIR}/bench/model_bench.cpp)
  # --train times the trainer's step (lagat_training, defined later in common/).
  target_link_libraries(model_bench PRIVATE lagat_model lagat_training lagat_dataset lagat_gen
                        lagat_search CLI11::CLI11)
endif()
