# One library per concern, each a folder with include/lagat/<concern>/ and src/.
# Every folder with a CMakeLists.txt is added; only common/model and common/training include torch.
file(GLOB LAGAT_COMMON_DIRS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
set(LAGAT_COMMON_ORDER util mapf)  # foundations first, the rest alphabetically
foreach(d ${LAGAT_COMMON_DIRS})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${d} AND NOT d IN_LIST LAGAT_COMMON_ORDER)
    list(APPEND LAGAT_COMMON_ORDER ${d})
  endif()
endforeach()

# A static lagat library linked into a shared object (the Python module, the torch
# plugin) must be position-independent: lagat_make_pic(target) gives it and every
# lagat library it reaches PIC (the binaries are unaffected).
function(lagat_make_pic target)
  get_target_property(type ${target} TYPE)
  get_target_property(done ${target} LAGAT_PIC_SET)
  if(done OR NOT type STREQUAL "STATIC_LIBRARY")
    return()
  endif()
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON LAGAT_PIC_SET ON)
  get_target_property(deps ${target} LINK_LIBRARIES)
  foreach(d ${deps})
    if(TARGET ${d} AND d MATCHES "^lagat_")
      lagat_make_pic(${d})
    endif()
  endforeach()
endfunction()

# Eigen's kernels are chosen at compile time: without -march the GEMMs run SSE2
# (3.5x slower here than AVX-512). Only the kernel translation units get the flag
# (the Eigen inference engine, the fused training attention; Eigen is used nowhere
# else), so LAGAT_NATIVE=OFF gives binaries for any x86-64.
option(LAGAT_NATIVE "Compile the Eigen kernels for this machine's CPU (-march=native)" ON)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native LAGAT_HAS_MARCH_NATIVE)
# GCC 12 warns inside its own avx512fintrin.h (_mm512_undefined_ps reads as an
# uninitialised value, GCC bug 105593): a false positive, muted for these files only.
set(LAGAT_KERNEL_FLAGS -Wno-maybe-uninitialized)
if(LAGAT_NATIVE AND LAGAT_HAS_MARCH_NATIVE)
  list(APPEND LAGAT_KERNEL_FLAGS -march=native)
endif()

foreach(d ${LAGAT_COMMON_ORDER})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
