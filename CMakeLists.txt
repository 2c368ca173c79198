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
# build/compile_commands.json: the compile database of scripts/lint (clang-tidy).
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wpedantic)

# The instruction set the code is compiled for (-march=COSIM_ARCH): "native",
# the default, is this machine's CPU (AVX-512 and FMA here: the fluid's step
# about 9 % faster than generic x86-64; README "Performance"); the binaries
# then run only on CPUs with the same instructions. For binaries that must run
# elsewhere, give a portable level (-DCOSIM_ARCH=x86-64-v3, or x86-64), or ""
# for the compiler's default. One level for every target: Eigen's alignment
# and the inline code of its headers must be the same in every file of a
# program.
set(COSIM_ARCH "native" CACHE STRING "-march= for every target (native, x86-64-v3, x86-64, or empty for the compiler's default)")
if(COSIM_ARCH)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag("-march=${COSIM_ARCH}" COSIM_ARCH_SUPPORTED_${COSIM_ARCH})
  if(NOT COSIM_ARCH_SUPPORTED_${COSIM_ARCH})
    message(FATAL_ERROR "COSIM_ARCH=${COSIM_ARCH}: the compiler does not take -march=${COSIM_ARCH}; "
                        "give another level (x86-64-v3, x86-64) or -DCOSIM_ARCH= for its default")
  endif()
  add_compile_options(-march=${COSIM_ARCH})
  # GCC 12 reports Eigen's AVX-512 packet code (its own headers) as maybe
  # uninitialised when it inlines it; not a finding in this code.
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-maybe-uninitialized>)
endif()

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
