cmake_minimum_required(VERSION 3.20)
project(fricjam VERSION 0.1.0 LANGUAGES CXX)

# Reproducible numerics: Release by default, -O3, no -ffast-math, and no FMA contraction, so that
# a result does not depend on whether the compiler fused a multiply and an add.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# -fno-math-errno only stops sqrt from setting errno (which would keep the pair loop scalar).
add_compile_options(-ffp-contract=off -fno-fast-math -fno-math-errno -Wall -Wextra -Wpedantic)
# Vector units of the build machine. Results do not depend on it: without contraction or
# reassociation, vector and scalar IEEE arithmetic give the same bits.
option(FJ_NATIVE "Compile for the vector units of this machine (-march=native)" ON)
if(FJ_NATIVE)
  add_compile_options(-march=native)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(OpenMP REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
enable_language(C)  # FindHDF5 test-compiles a C program
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(OpenSSL REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(GSL REQUIRED)

add_subdirectory(src)
add_subdirectory(stages)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
