# CapsuleFT: front-tracking simulation of elastic capsules (Li & Sarkar 2008)
# on deal.II. One library with all the code, a thin executable, GoogleTest
# tests registered with ctest under the labels unit, regression and mpi.
cmake_minimum_required(VERSION 3.13)

find_package(deal.II 9.4 QUIET
  HINTS ${deal.II_DIR} ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
if(NOT ${deal.II_FOUND})
  message(FATAL_ERROR "\n*** deal.II >= 9.4 was not found. On Debian 12 run "
    "scripts/install-dependencies.sh, or pass -DDEAL_II_DIR=/path/to/deal.II.\n")
endif()
foreach(_feature TRILINOS P4EST MPI HDF5)
  if(NOT DEAL_II_WITH_${_feature})
    message(FATAL_ERROR "\n*** deal.II at ${DEAL_II_PATH} was configured "
      "without ${_feature}; CapsuleFT needs deal.II with Trilinos, p4est, MPI "
      "and HDF5 (Debian's libdeal.ii-dev has all four).\n")
  endif()
endforeach()

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug or Release" FORCE)
endif()

deal_ii_initialize_cached_variables()
project(CapsuleFT LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The band LU of the Stokes mode systems (zgbtrf/zgbtrs); Debian's
# libdeal.ii-dev brings liblapack-dev.
find_package(LAPACK REQUIRED)
find_path(FFTW3_INCLUDE_DIR fftw3.h)
find_library(FFTW3_LIBRARY fftw3)
if(NOT FFTW3_INCLUDE_DIR OR NOT FFTW3_LIBRARY)
  message(FATAL_ERROR "\n*** FFTW3 was not found (Debian: libfftw3-dev).\n")
endif()

# AddressSanitizer + UndefinedBehaviorSanitizer over the whole build (the
# library, the executable, the tests): scripts/sanitize.sh uses it.
option(CAPSULE_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(CAPSULE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every source below source/ but the executable's main.cc (the fluid's
# discretizations sit one folder deeper, source/fluid/<arrangement>/).
file(GLOB_RECURSE CAPSULE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/*.cc)
list(REMOVE_ITEM CAPSULE_SOURCES ${CMAKE_SOURCE_DIR}/source/main.cc)
# Shared, so that each discretization's registration (a static object in
# its own folder that nothing else refers to) is always loaded.
add_library(capsuleft SHARED ${CAPSULE_SOURCES})
target_include_directories(capsuleft PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_include_directories(capsuleft PUBLIC ${FFTW3_INCLUDE_DIR})
target_link_libraries(capsuleft Eigen3::Eigen ${FFTW3_LIBRARY} ${LAPACK_LIBRARIES})
deal_ii_setup_target(capsuleft)

add_subdirectory(benchmarks)

add_executable(capsule-ft source/main.cc)
target_link_libraries(capsule-ft capsuleft)
deal_ii_setup_target(capsule-ft)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
