# Parachute-inflation co-simulation: fluid (ALE Navier-Stokes) and structure
# (mass-spring-damper) solvers coupled through ZeroMQ. See README.md.
cmake_minimum_required(VERSION 3.25)
project(parachute_cosim LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra -Wpedantic)

option(COSIM_BUILD_TESTS "Build unit and interface tests" ON)

# Every dependency comes from a Debian package (scripts/setup installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(cppzmq REQUIRED)
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial sunlinsoldense sunlinsolband sunmatrixdense sunmatrixband)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 2.1 REQUIRED CONFIG)  # header-only: the programs' command lines
# LAPACKE (Debian liblapacke-dev) ships no CMake package: its header and library.
find_path(LAPACKE_INCLUDE_DIR lapacke.h)
find_library(LAPACKE_LIBRARY lapacke)
if(NOT LAPACKE_INCLUDE_DIR OR NOT LAPACKE_LIBRARY)
  message(FATAL_ERROR "LAPACKE not found (lapacke.h, liblapacke): install Debian's liblapacke-dev (scripts/setup does)")
endif()
add_library(lapacke::lapacke UNKNOWN IMPORTED)
set_target_properties(lapacke::lapacke PROPERTIES IMPORTED_LOCATION ${LAPACKE_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${LAPACKE_INCLUDE_DIR})
# The fluid's kernels share their loops among threads (fluid.threads, docs/fluid.md).
find_package(OpenMP REQUIRED COMPONENTS CXX)
if(COSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
endif()

# HDF5's FindModule exports hdf5::hdf5 since CMake 3.19.
if(NOT TARGET hdf5::hdf5)
  message(FATAL_ERROR "hdf5::hdf5 imported target not found")
endif()

add_subdirectory(common)
add_subdirectory(proto)
add_subdirectory(coupler)
add_subdirectory(structure)
add_subdirectory(fluid)
add_subdirectory(bench)
if(COSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
