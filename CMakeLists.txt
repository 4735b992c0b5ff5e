cmake_minimum_required(VERSION 3.25)
project(heavesim VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HEAVESIM_NATIVE "Optimise for the build machine's CPU (-march=native)" ON)
option(HEAVESIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEAVESIM_BENCH "Build the Google Benchmark programs in bench/" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O3)
  if(HEAVESIM_NATIVE)
    # GCC 12 reports false maybe-uninitialized warnings inside its AVX-512 intrinsics with Eigen
    add_compile_options(-march=native -Wno-maybe-uninitialized)
  endif()
endif()
if(HEAVESIM_SANITIZE)
  # -O1 -g1 (line tables for the reports): half the compile time of -O2 -g, which made the sanitizer stage
  # the larger part of CI and ran it past its 90 minutes (solver/algorithms.cpp under ASan+UBSan: 43 CPU s
  # at -O1 -g1, 92 at -O2 -g, 16 for the Release build). These come after CMAKE_CXX_FLAGS_<CONFIG> on the
  # command line and win.
  add_compile_options(-O1 -g1 -DNDEBUG)
  # UBSan without the checks whose faults ASan reports itself (null, object-size: an access outside any
  # object) or that are no fault on x86-64 (alignment; Eigen aligns its own vectorised data) or in this
  # code base (vptr: no casts between polymorphic types): they are half of the sanitizer build's compile
  # time (solver/algorithms.cpp: 22 CPU s without them, 43 with). The UB that ASan cannot see stays:
  # integer overflow, shifts, division by zero, invalid enum and bool loads, bounds of arrays, float
  # casts out of range, missing return, unreachable, pointer overflow, nonnull attributes.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr,alignment,null,object-size
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
include(GoogleTest)
enable_testing()

# SUNDIALS 6.4 from Debian. Its CMake package drags in every optional back end
# (MPI, PETSc, Trilinos), so the few libraries we use are found directly.
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h REQUIRED)
foreach(lib cvode ida nvecserial sunmatrixdense sunmatrixsparse sunlinsoldense sunlinsolklu sunnonlinsolfixedpoint sunnonlinsolnewton generic)
  find_library(SUNDIALS_${lib}_LIB sundials_${lib} REQUIRED)
  list(APPEND SUNDIALS_LIBS ${SUNDIALS_${lib}_LIB})
endforeach()
find_library(KLU_LIB klu REQUIRED)
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
add_library(heavesim_sundials INTERFACE)
target_include_directories(heavesim_sundials SYSTEM INTERFACE ${SUNDIALS_INCLUDE_DIR} ${KLU_INCLUDE_DIR})
target_link_libraries(heavesim_sundials INTERFACE ${SUNDIALS_LIBS} ${KLU_LIB})

# heavesim_add_tests(<name> SOURCES ... LIBS ...): one GoogleTest executable,
# every TEST registered with CTest.
# SLOW: a gtest filter pattern (e.g. "Suite.*") whose tests carry the CTest label `slow` (discovered
# apart from the others; .ci/run's sanitizer stage leaves the label out).
function(heavesim_add_tests name)
  cmake_parse_arguments(T "" "SLOW" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  if(T_SLOW)
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                         TEST_FILTER "-${T_SLOW}"
                         PROPERTIES ENVIRONMENT "HEAVESIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                         TEST_FILTER "${T_SLOW}"
                         PROPERTIES ENVIRONMENT "HEAVESIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}" LABELS slow)
  else()
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                         PROPERTIES ENVIRONMENT "HEAVESIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endif()
endfunction()

# Developers may configure a subset while other parts are under construction,
# e.g. -DHEAVESIM_PARTS="solver;hydro". The default builds everything.
set(HEAVESIM_PARTS "solver;hydro;pneumatics;models;app;validation;bench" CACHE STRING "Directories to build")
foreach(part IN LISTS HEAVESIM_PARTS)
  if(part STREQUAL "bench")
    if(HEAVESIM_BENCH)
      find_package(benchmark REQUIRED)
      add_subdirectory(bench)
    endif()
  else()
    add_subdirectory(${part})
  endif()
endforeach()

# The layering rule (solver <- hydro, pneumatics <- models <- app) is a test.
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/scripts/check_layering.cmake)
# No include cycle between the project's files (a .cpp and its .hpp are one unit).
add_test(NAME include_cycles COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/scripts/check_include_cycles.cmake)
