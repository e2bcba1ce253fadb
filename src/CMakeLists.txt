# Copyright (c) 2026 the beadpack authors
# SPDX-License-Identifier: MIT
#
# One library per layer (see ARCHITECTURE.md). Sources are globbed per folder so that
# a new file in a module needs no edit here; the link lines below are the dependency
# arrows of the design, each library linking exactly the modules its sources include
# (scripts/check-includes compares them with the includes and with ARCHITECTURE.md's
# table): a packer never links another packer.

add_library(beadpack_core STATIC)
file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
target_sources(beadpack_core PRIVATE ${core_sources} ${CMAKE_BINARY_DIR}/generated/Revision.cpp)
add_dependencies(beadpack_core beadpack_revision)
target_include_directories(beadpack_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(beadpack_core PUBLIC Eigen3::Eigen PRIVATE beadpack_warnings)
target_compile_definitions(beadpack_core PRIVATE BEADPACK_VERSION="${PROJECT_VERSION}")
# OFF builds only the portable one-lane and baseline kernels, as on a CPU without SSE2/AVX2
# (what aarch64 gets anyway): the way to test that path on x86 (core/Cpu.hpp).
option(BEADPACK_SIMD "x86 SIMD kernels (SSE2/AVX2 lanes, chosen at run time)" ON)
target_compile_definitions(beadpack_core PUBLIC BEADPACK_SIMD=$<BOOL:${BEADPACK_SIMD}>)

macro(beadpack_module name dir)
  file(GLOB ${name}_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT ${name}_sources)
    # A module whose first source has not landed yet still links.
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}_empty.cpp "")
    set(${name}_sources ${CMAKE_CURRENT_BINARY_DIR}/${name}_empty.cpp)
  endif()
  add_library(${name} STATIC ${${name}_sources})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE beadpack_warnings)
endmacro()

beadpack_module(beadpack_geometry geometry)
target_link_libraries(beadpack_geometry PUBLIC beadpack_core PRIVATE Boost::headers)

beadpack_module(beadpack_scene scene)
target_link_libraries(beadpack_scene PUBLIC beadpack_core nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus)

beadpack_module(beadpack_neighbors neighbors)
target_link_libraries(beadpack_neighbors PUBLIC beadpack_core)

# The packer contract (packers/*.hpp: Method, RunResult, RunInfo, RunOptions), header only:
# the packers and io include it without linking the factory. Its functions (run_method,
# method_name, parse_method) are defined in packers/Factory.cpp: callers link beadpack_packers.
add_library(beadpack_packer_contract INTERFACE)
target_include_directories(beadpack_packer_contract INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(beadpack_packer_contract INTERFACE beadpack_core beadpack_scene)

beadpack_module(beadpack_dem packers/dem)
target_link_libraries(beadpack_dem PUBLIC beadpack_core beadpack_geometry beadpack_scene
  beadpack_neighbors beadpack_packer_contract OpenMP::OpenMP_CXX)
# The AVX2 pair kernel passes 32-byte vectors only between functions inlined into it
# (packers/dem/Lanes.hpp); GCC's note that such vectors change the ABI without AVX is about
# calls across files, which never happen here. PUBLIC: the lane templates are instantiated
# in the tests that include the headers too.
target_compile_options(beadpack_dem PUBLIC $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)

beadpack_module(beadpack_deposition packers/deposition)
target_link_libraries(beadpack_deposition PUBLIC beadpack_core beadpack_geometry beadpack_scene
  beadpack_neighbors beadpack_packer_contract)

beadpack_module(beadpack_ls packers/ls)
target_link_libraries(beadpack_ls PUBLIC beadpack_core beadpack_geometry beadpack_scene
  beadpack_neighbors beadpack_packer_contract)
# The contact scan's 32-byte vectors cross only always-inline helpers (packers/ls/ContactScan.cpp):
# the same reason as beadpack_dem's.
target_compile_options(beadpack_ls PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)

beadpack_module(beadpack_packers packers)
target_link_libraries(beadpack_packers PUBLIC beadpack_core beadpack_packer_contract
  beadpack_dem beadpack_deposition beadpack_ls)

# voro++ (Debian voro++-dev, for the Laguerre cells of analysis/Tessellation) ships no CMake
# config: found here and wrapped as an imported target.
find_path(VOROPP_INCLUDE_DIR voro++.hh PATH_SUFFIXES voro++ REQUIRED)
find_library(VOROPP_LIBRARY NAMES voro++ REQUIRED)
add_library(voro++::voro++ UNKNOWN IMPORTED)
set_target_properties(voro++::voro++ PROPERTIES IMPORTED_LOCATION ${VOROPP_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${VOROPP_INCLUDE_DIR})

# analysis takes the scene's AnalysisSettings (scene/Scene.hpp) as its input.
beadpack_module(beadpack_analysis analysis)
target_link_libraries(beadpack_analysis PUBLIC beadpack_core beadpack_geometry beadpack_scene
  beadpack_neighbors PRIVATE Boost::graph voro++::voro++ OpenMP::OpenMP_CXX)

beadpack_module(beadpack_stats stats)
target_link_libraries(beadpack_stats PUBLIC beadpack_core PRIVATE GSL::gsl)

beadpack_module(beadpack_io io)
target_link_libraries(beadpack_io PUBLIC beadpack_core beadpack_scene beadpack_analysis
  beadpack_packer_contract nlohmann_json::nlohmann_json)

file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(beadpack ${app_sources})
target_link_libraries(beadpack PRIVATE beadpack_core beadpack_scene beadpack_neighbors
  beadpack_packer_contract beadpack_packers beadpack_dem beadpack_deposition beadpack_ls
  beadpack_analysis beadpack_stats beadpack_io CLI11::CLI11 nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
  Threads::Threads beadpack_warnings)
set_target_properties(beadpack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# MPI (top-level CMakeLists.txt: BEADPACK_MPI = AUTO, ON or OFF; OpenMPI from Debian).
if(BEADPACK_MPI_ENABLED)
  target_link_libraries(beadpack PRIVATE MPI::MPI_CXX)
endif()
target_compile_definitions(beadpack PRIVATE BEADPACK_MPI=$<BOOL:${BEADPACK_MPI_ENABLED}>)
