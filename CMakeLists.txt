cmake_minimum_required(VERSION 3.18)
project(lagat VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LAGAT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(LAGAT_BUILD_TESTS "Build the GoogleTest unit tests" ON)
option(LAGAT_WITH_TORCH "Build the model and the stages that need libtorch (train, finetune, LaGAT in solve)" ON)
option(LAGAT_FUZZ "Build only the libFuzzer targets of the file readers (clang; tests/fuzz)" OFF)

add_compile_options(-Wall -Wextra)
if(LAGAT_FUZZ)
  # Every library instrumented for libFuzzer's coverage and checked by ASan+UBSan;
  # libtorch is not instrumented, so the torch code is left out.
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LAGAT_FUZZ needs clang: cmake -DCMAKE_CXX_COMPILER=clang++ -DLAGAT_FUZZ=ON")
  endif()
  set(LAGAT_WITH_TORCH OFF CACHE BOOL "" FORCE)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LAGAT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Threads REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)

# Where tests and benchmarks look for the shared benchmark maps and fixtures
# (optional: tests that need them skip when the folder is absent).
set(LAGAT_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Benchmark maps and lacam3 fixtures")

add_subdirectory(common)
if(LAGAT_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(gen_instances)
add_subdirectory(expert)
add_subdirectory(dataset)
add_subdirectory(train)
add_subdirectory(finetune)
add_subdirectory(solve)

if(LAGAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
