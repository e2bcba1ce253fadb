# Copyright (c) 2026 the beadpack authors
# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.22)
project(beadpack VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BEADPACK_WERROR "Treat warnings as errors (on by default under CI=true)" OFF)
if(DEFINED ENV{CI} AND "$ENV{CI}" STREQUAL "true")
  set(BEADPACK_WERROR ON)
endif()
option(BEADPACK_TESTS "Build the tests" ON)
option(BEADPACK_PYTHON "The Python module (python/), where pybind11 and a python3 with numpy are found" ON)
option(BEADPACK_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; scripts/fuzz runs them)" OFF)

# Every dependency is a Debian package (scripts/setup installs them); nothing is downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(Threads REQUIRED)

# No code reads errno after a math call: without it, std::sqrt is one instruction instead of a
# test and a library call on the hot paths. Results are unchanged (IEEE sqrt either way).
add_compile_options($<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>)

add_library(beadpack_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false -Wrestrict hits inside libstdc++'s std::string
# operator+ at -O2 and above (GCC bugs 105329, 105651); they are not in our code.
target_compile_options(beadpack_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict> $<$<BOOL:${BEADPACK_WERROR}>:-Werror>)

# The git revision goes into every output file, so any result can be rerun exactly. It is
# read at every build (cmake/GitRevision.cmake writes core's Revision.cpp only when it
# changed): a binary built after a commit names that commit, not the last configure's.
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
  -DOUT=${CMAKE_BINARY_DIR}/generated/Revision.cpp -P ${CMAKE_SOURCE_DIR}/cmake/GitRevision.cmake)
add_custom_target(beadpack_revision ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUT=${CMAKE_BINARY_DIR}/generated/Revision.cpp -P ${CMAKE_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/Revision.cpp
  COMMENT "git revision")

if(BEADPACK_FUZZ)
  include(fuzz/Instrument.cmake)  # before src/: every library is instrumented
endif()
# MPI (app/Mpi.hpp): `mpirun -n K beadpack sweep|compare` spreads the runs over ranks.
# AUTO (the default) builds it where an MPI library is found, as ./scripts/setup installs
# OpenMPI, so the suite's MPI test runs; ON requires it, OFF leaves it out. A binary built
# with it starts MPI only when a launcher started it (app/Mpi.cpp), so serial runs pay nothing.
set(BEADPACK_MPI AUTO CACHE STRING "MPI for sweep and compare: AUTO (where found), ON or OFF")
set_property(CACHE BEADPACK_MPI PROPERTY STRINGS AUTO ON OFF)
if(BEADPACK_MPI STREQUAL "AUTO")
  find_package(MPI QUIET COMPONENTS CXX)
  set(BEADPACK_MPI_ENABLED ${MPI_CXX_FOUND})
elseif(BEADPACK_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  set(BEADPACK_MPI_ENABLED ON)
else()
  set(BEADPACK_MPI_ENABLED OFF)
endif()
if(BEADPACK_MPI_ENABLED)
  message(STATUS "beadpack: MPI on (${MPIEXEC_EXECUTABLE})")
else()
  message(STATUS "beadpack: MPI off (BEADPACK_MPI=${BEADPACK_MPI}; Debian: libopenmpi-dev openmpi-bin)")
endif()
add_subdirectory(src)
if(BEADPACK_FUZZ)
  add_subdirectory(fuzz)
endif()
if(BEADPACK_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BEADPACK_PYTHON)
  add_subdirectory(python)
else()
  message(STATUS "beadpack: BEADPACK_PYTHON=OFF: the Python module is not built")
endif()
