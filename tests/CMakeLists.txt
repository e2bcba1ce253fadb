# Copyright (c) 2026 the beadpack authors
# SPDX-License-Identifier: MIT
#
# One Catch2 binary per kind of test; files are globbed, so a new test file needs no edit.
# Every test case is registered with CTest on its own (catch_discover_tests).
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(beadpack_test_support STATIC support/catch_main.cpp)
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
target_sources(beadpack_test_support PRIVATE ${support_sources})
target_include_directories(beadpack_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(beadpack_test_support PUBLIC Catch2::Catch2 beadpack_io beadpack_packers
  beadpack_analysis beadpack_stats beadpack_scene beadpack_neighbors beadpack_geometry beadpack_core
  nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX PRIVATE beadpack_warnings)
target_compile_definitions(beadpack_test_support PUBLIC
  BEADPACK_SOURCE_DIR="${CMAKE_SOURCE_DIR}" BEADPACK_BINARY="$<TARGET_FILE:beadpack>"
  BEADPACK_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")

foreach(kind unit conformance validation)
  file(GLOB ${kind}_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*.cpp)
  if(${kind}_sources)
    add_executable(test_${kind} ${${kind}_sources})
    target_link_libraries(test_${kind} PRIVATE beadpack_test_support beadpack_warnings)
    add_dependencies(test_${kind} beadpack)
    catch_discover_tests(test_${kind} TEST_PREFIX "${kind}: " PROPERTIES TIMEOUT 900)
  endif()
endforeach()
