# One library per concern, each a folder with include/lagat/<concern>/ and src/.
# Every folder with a CMakeLists.txt is added; only common/model includes torch.
file(GLOB LAGAT_COMMON_DIRS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
set(LAGAT_COMMON_ORDER util mapf)  # foundations first, the rest alphabetically
foreach(d ${LAGAT_COMMON_DIRS})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${d} AND NOT d IN_LIST LAGAT_COMMON_ORDER)
    list(APPEND LAGAT_COMMON_ORDER ${d})
  endif()
endforeach()
foreach(d ${LAGAT_COMMON_ORDER})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
