# Copyright (c) 2026 the beadpack authors
# SPDX-License-Identifier: MIT
#
# Tests live in tests/<kind>/<area>/*.cpp (kind: unit, conformance, validation; area: the
# module under test). Each (kind, area) is one Catch2 binary linking only what that area
# needs, so a module's tests build without the rest; files are globbed, so a new test file
# needs no edit. Every test case is registered with CTest on its own, labelled with its kind
# (`ctest -L unit` is the fast loop) and, when its TEST_CASE carries the Catch2 tag [slow]
# (more than ~20 s on the shared 2-core machine), also `slow` (`ctest -LE slow` skips those).
find_package(Catch2 2 REQUIRED)
# Seconds a test case may take; ./scripts/test --sanitize raises it (ASan and UBSan make the
# slow cases 3-5 times slower).
set(BEADPACK_TEST_TIMEOUT 900 CACHE STRING "Timeout of each test case, s")
include(Catch)

file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
# Compiled once (Catch2's main included) and linked into every test binary.
add_library(beadpack_test_support STATIC ${support_sources} ${CMAKE_CURRENT_SOURCE_DIR}/catch_main.cpp)
target_include_directories(beadpack_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(beadpack_test_support PUBLIC Catch2::Catch2 beadpack_core
  PRIVATE beadpack_warnings)
target_compile_definitions(beadpack_test_support PUBLIC
  BEADPACK_SOURCE_DIR="${CMAKE_SOURCE_DIR}" BEADPACK_BINARY="${CMAKE_BINARY_DIR}/beadpack")
if(BEADPACK_MPI_ENABLED)
  # The MPI build's test (tests/unit/app/test_mpi_cli.cpp) starts the binary under mpiexec.
  target_compile_definitions(beadpack_test_support PUBLIC BEADPACK_MPI=1
    BEADPACK_MPIEXEC="${MPIEXEC_EXECUTABLE}")
else()
  # The MPI test is then not built: CTest lists it as skipped, with the reason.
  add_test(NAME "unit/app: mpiexec -n 2 (skipped: no MPI build)"
    COMMAND sh -c "echo 'no MPI library was found (Debian: libopenmpi-dev openmpi-bin; ./scripts/setup installs them)'; exit 77")
  set_tests_properties("unit/app: mpiexec -n 2 (skipped: no MPI build)" PROPERTIES SKIP_RETURN_CODE 77)
endif()

# What each area's tests link (beyond core and the test support).
set(area_libs_core "")
set(area_libs_geometry beadpack_geometry)
set(area_libs_neighbors beadpack_neighbors)
set(area_libs_scene beadpack_scene)
set(area_libs_io beadpack_io beadpack_scene)
set(area_libs_dem beadpack_dem)
set(area_libs_deposition beadpack_deposition)
set(area_libs_ls beadpack_ls)
set(area_libs_analysis beadpack_analysis beadpack_io)
set(area_libs_stats beadpack_stats beadpack_io)
set(area_libs_app beadpack_io beadpack_packers beadpack_analysis beadpack_stats)
set(area_libs_packers beadpack_packers beadpack_io beadpack_analysis)
set(area_libs_hard_cases beadpack_packers)

foreach(kind unit conformance validation)
  file(GLOB areas RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/${kind} CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*)
  foreach(area IN LISTS areas)
    if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${area})
      continue()
    endif()
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${area}/*.cpp)
    if(NOT sources)
      continue()
    endif()
    set(target test_${kind}_${area})
    add_executable(${target} ${sources})
    target_link_libraries(${target} PRIVATE beadpack_test_support ${area_libs_${area}}
      OpenMP::OpenMP_CXX beadpack_warnings)
    if(area STREQUAL "app" OR area STREQUAL "packers" OR kind STREQUAL "conformance")
      add_dependencies(${target} beadpack)  # these tests run the executable
    endif()
    # --warn NoTests: a name filter that matches nothing (a renamed test) fails loudly.
    # The prefix has no trailing space: the discovery step would drop it.
    set(prefix "${kind}/${area}:")
    # OMP_WAIT_POLICY=PASSIVE: CTest -j2 runs two tests of two OpenMP threads each on two
    # cores, and libgomp's spinning barriers then wait out a time slice per barrier; on the
    # CI machine two 10-second DEM tests took 900 s that way. Sleeping waiters leave the core
    # to the thread with work. Results do not depend on it (static schedules, fixed order).
    catch_discover_tests(${target} TEST_PREFIX "${prefix}" EXTRA_ARGS --warn NoTests
      PROPERTIES TIMEOUT ${BEADPACK_TEST_TIMEOUT} LABELS ${kind} ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
    # The [slow] cases get the label `slow` too, from the binary itself each time CTest reads
    # the tests (after the discovered list), so a new tag needs no edit and no reconfigure.
    file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${target}_slow_labels.cmake CONTENT
"if(EXISTS \"$<TARGET_FILE:${target}>\")
  execute_process(COMMAND \"$<TARGET_FILE:${target}>\" [slow] --list-test-names-only
    OUTPUT_VARIABLE names RESULT_VARIABLE result ERROR_QUIET)
  string(REPLACE \"\\n\" \";\" names \"\${names}\")
  foreach(name IN LISTS names)
    if(NOT \"\${name}\" STREQUAL \"\")
      set_tests_properties(\"${prefix}\${name}\" PROPERTIES LABELS \"${kind};slow\")
    endif()
  endforeach()
  # [threads] cases time many tiny parallel regions on two threads: they hold both CTest
  # slots, so no other test's threads share their cores.
  execute_process(COMMAND \"$<TARGET_FILE:${target}>\" [threads] --list-test-names-only
    OUTPUT_VARIABLE names RESULT_VARIABLE result ERROR_QUIET)
  string(REPLACE \"\\n\" \";\" names \"\${names}\")
  foreach(name IN LISTS names)
    if(NOT \"\${name}\" STREQUAL \"\")
      set_tests_properties(\"${prefix}\${name}\" PROPERTIES PROCESSORS 2)
    endif()
  endforeach()
endif()
")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
      ${CMAKE_CURRENT_BINARY_DIR}/${target}_slow_labels.cmake)
  endforeach()
endforeach()

# The study scripts' tests (experiments/scripts/tests/test_*.py): standard-library Python that
# drives the binary, as a study does. python3 is one of ./scripts/setup's packages.
find_package(Python3 3.8 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME "unit/experiments: study scripts (experiments/scripts/tests)"
    COMMAND ${Python3_EXECUTABLE} -m unittest discover
      -s ${CMAKE_SOURCE_DIR}/experiments/scripts/tests -v)
  set_tests_properties("unit/experiments: study scripts (experiments/scripts/tests)" PROPERTIES
    LABELS unit TIMEOUT 300 ENVIRONMENT
    "BEADPACK_BIN=$<TARGET_FILE:beadpack>;BEADPACK_SOURCE_DIR=${CMAKE_SOURCE_DIR};OMP_WAIT_POLICY=PASSIVE")
else()
  add_test(NAME "unit/experiments: study scripts (skipped: no python3)"
    COMMAND sh -c "echo 'no python3 was found (./scripts/setup installs it)'; exit 77")
  set_tests_properties("unit/experiments: study scripts (skipped: no python3)" PROPERTIES
    SKIP_RETURN_CODE 77)
endif()
