# The `lagat` Python module (docs/python.md): the native core _lagat (pybind11) on the
# same libraries as solve, and the package around it. The build tree's package is
# build/python/lagat (PYTHONPATH=build/python); cmake --install puts it in
# PREFIX/${LAGAT_PYTHON_INSTALL_DIR}.
pybind11_add_module(_lagat src/lagat_module.cpp)
target_link_libraries(_lagat PRIVATE lagat_guidance lagat_inference lagat_gen lagat_render
                      lagat_mapf lagat_model_spec lagat_util spdlog::spdlog)
target_compile_definitions(_lagat PRIVATE LAGAT_VERSION="${PROJECT_VERSION}")
set(LAGAT_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/lagat)
set_target_properties(_lagat PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${LAGAT_PYTHON_PACKAGE_DIR})

# A static library linked into the module must be position-independent
# (lagat_make_pic, common/CMakeLists.txt).
foreach(d lagat_guidance lagat_inference lagat_gen lagat_render lagat_mapf lagat_model_spec lagat_util)
  lagat_make_pic(${d})
endforeach()

set(LAGAT_PYTHON_FILES lagat/__init__.py lagat/__init__.pyi lagat/py.typed)
foreach(f ${LAGAT_PYTHON_FILES})
  configure_file(${f} ${CMAKE_BINARY_DIR}/python/${f} COPYONLY)
endforeach()

install(TARGETS _lagat LIBRARY DESTINATION ${LAGAT_PYTHON_INSTALL_DIR}/lagat)
install(FILES ${LAGAT_PYTHON_FILES} DESTINATION ${LAGAT_PYTHON_INSTALL_DIR}/lagat)
