cmake_minimum_required(VERSION 3.25)
project(biofsi VERSION 0.1.0 LANGUAGES CXX)

# One project, folders mirror the architecture (see solver/README.md).
option(BIOFSI_NATIVE "Compile for the build machine's CPU (-march=native)" ON)
option(BIOFSI_WITH_PALABOS_BENCH "Build the Palabos reference benchmark (needs libplb-dev, MPI)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# GCC 12 reports false -W(maybe-)uninitialized inside its own AVX-512
# intrinsics headers when Eigen is inlined with -march=native (GCC bug 105593).
add_compile_options(-Wall -Wextra -Wno-maybe-uninitialized -Wno-uninitialized)
if(BIOFSI_NATIVE)
  add_compile_options(-march=native)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

include(solver/cmake/Dependencies.cmake)

enable_testing()
add_subdirectory(solver)
add_subdirectory(tests)
add_subdirectory(validation)
