find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB LAGAT_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
add_executable(unit_tests ${LAGAT_UNIT_TESTS})
target_link_libraries(unit_tests PRIVATE lagat_mapf GTest::gtest GTest::gtest_main Threads::Threads)
target_compile_definitions(unit_tests PRIVATE
  LAGAT_SHARED_DIR="${LAGAT_SHARED_DIR}"
  LAGAT_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
