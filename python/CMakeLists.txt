# Copyright (c) 2026 the beadpack authors
# SPDX-License-Identifier: MIT
#
# The Python module `beadpack` (pybind11, Debian's pybind11-dev; numpy at run time), built into
# build/python so that `PYTHONPATH=build/python python3 -c "import beadpack"` works without an
# install. It links the same static libraries as the command line and compiles the four app
# files that hold the CLI's pipeline (run, the packing input of analyze, analyze's report, the
# start packing of ls --from):
# the same code gives the same packing, bit for bit.

# The interpreter must be one that has numpy: a pyenv or virtualenv python3 first on PATH may
# lack it while Debian's /usr/bin/python3 has python3-numpy. The first of -DPython3_EXECUTABLE,
# /usr/bin/python3 and the python3 on PATH that imports numpy is the module's (and the tests').
find_program(beadpack_path_python3 NAMES python3 NO_CACHE)
set(beadpack_python_candidates ${Python3_EXECUTABLE})
if(NOT Python3_EXECUTABLE)
  set(beadpack_python_candidates /usr/bin/python3 ${beadpack_path_python3})
endif()
set(beadpack_python_numpy "")
foreach(candidate ${beadpack_python_candidates})
  if(EXISTS ${candidate})
    execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE no_numpy
      OUTPUT_QUIET ERROR_QUIET)
    if(no_numpy EQUAL 0)
      set(beadpack_python_numpy ${candidate})
      break()
    endif()
  endif()
endforeach()
if(NOT beadpack_python_numpy)
  message(STATUS "beadpack: no python3 with numpy among ${beadpack_python_candidates} (Debian: "
                 "python3-numpy): the Python module is not built")
  return()
endif()
set(Python3_EXECUTABLE ${beadpack_python_numpy} CACHE FILEPATH "The Python of the beadpack module")
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python3_FOUND)
  message(STATUS "beadpack: no Python headers for ${Python3_EXECUTABLE} (Debian: python3-dev): "
                 "the Python module is not built")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "beadpack: no pybind11 (Debian: pybind11-dev): the Python module is not built")
  return()
endif()
message(STATUS "beadpack: the Python module for ${Python3_EXECUTABLE} "
               "(Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")

# NO_EXTRAS: no link-time optimisation (a slower build for no gain: the work is in the static
# libraries) and no stripping.
pybind11_add_module(python_module MODULE NO_EXTRAS Module.cpp
  ${PROJECT_SOURCE_DIR}/src/app/RunPipeline.cpp ${PROJECT_SOURCE_DIR}/src/app/ContainerArg.cpp
  ${PROJECT_SOURCE_DIR}/src/app/AnalyzeReport.cpp ${PROJECT_SOURCE_DIR}/src/app/StartPacking.cpp)
target_link_libraries(python_module PRIVATE beadpack_core beadpack_scene beadpack_packers
  beadpack_analysis beadpack_io nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX beadpack_warnings)
# A shared object takes only position-independent code, and GCC's default -fPIE is not enough
# (libstdc++'s unique inline statics may be interposed): the libraries the module links are
# compiled -fPIC, the command line's too, so both run the same machine code.
# -fno-semantic-interposition keeps the inlining -fPIE allows; no code uses FMA or any other
# contraction (packers/dem/PairForces.hpp), so the bits are those of a -fPIE build either way
# (experiments/scripts/same_bits.sh, 2026-12-17). Every symbol but PyInit_beadpack stays
# inside the module.
set(beadpack_python_libraries beadpack_core beadpack_geometry beadpack_scene beadpack_neighbors
  beadpack_dem beadpack_deposition beadpack_ls beadpack_packers beadpack_analysis beadpack_io)
set_target_properties(${beadpack_python_libraries} PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(library ${beadpack_python_libraries})
  target_compile_options(${library} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-semantic-interposition>)
endforeach()
target_link_options(python_module PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(python_module PROPERTIES OUTPUT_NAME beadpack
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

if(BEADPACK_TESTS)
  add_test(NAME python_module
    COMMAND ${Python3_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/tests -v)
  set(beadpack_python_test_env
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;BEADPACK_BIN=$<TARGET_FILE:beadpack>;BEADPACK_SOURCE_DIR=${PROJECT_SOURCE_DIR};OMP_WAIT_POLICY=PASSIVE")
  # Under ./scripts/test --sanitize the module is instrumented and the interpreter is not: the
  # ASan runtime must be loaded first (LD_PRELOAD), and leaks are not checked, since CPython
  # frees little of what it holds at exit (the CLI's own tests check beadpack's leaks).
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
    # libstdc++ with it: ASan's __cxa_throw interceptor needs the real one at start-up, and
    # the interpreter does not link libstdc++.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
      OUTPUT_VARIABLE beadpack_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
      OUTPUT_VARIABLE beadpack_libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND beadpack_python_test_env "LD_PRELOAD=${beadpack_libasan}:${beadpack_libstdcxx}"
      "ASAN_OPTIONS=detect_leaks=0")
  endif()
  set_tests_properties(python_module PROPERTIES LABELS unit TIMEOUT 300 ENVIRONMENT
    "${beadpack_python_test_env}")
endif()
