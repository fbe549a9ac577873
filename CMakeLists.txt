cmake_minimum_required(VERSION 3.20)
project(shm_traffic VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The Python module (python/) links the project's static libraries into a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(SHM_BUILD_TESTS "Build the Catch2 test suite" ON)
option(SHM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (halting on error)" OFF)
option(SHM_FUZZ "Build the libFuzzer targets of tests/fuzz (Clang; implies the sanitizers)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ShmHelpers)
include(Sanitizers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
# SUMO (libsumo, libtraci): off builds and tests everything that does not need it.
option(SHM_WITH_SUMO "Build the SUMO clients (src/traffic/sumo) and what needs them (experiment, apps)" ON)
if(SHM_WITH_SUMO)
  find_package(SUMO REQUIRED CONFIG PATHS /usr/share/sumo/cmake)
endif()
message(STATUS "SHM_WITH_SUMO: ${SHM_WITH_SUMO}")
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# Data-parallel training and distributed sweeps (src/dist); on by default when MPI is installed.
find_package(MPI COMPONENTS CXX QUIET)
option(SHM_WITH_MPI "Build the MPI support of src/dist (mpirun -np N shm_train / shm_cosim)" ${MPI_CXX_FOUND})
if(SHM_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "SHM_WITH_MPI is ON but no MPI was found (Debian: apt-get install libopenmpi-dev openmpi-bin)")
endif()
message(STATUS "SHM_WITH_MPI: ${SHM_WITH_MPI}")

# Where the shipped scenarios and configs live; tests and apps find them through this.
set(SHM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(src)
add_subdirectory(apps)
# The shm_traffic Python package flies the experiment env. Not sanitized: Python would need the
# sanitizer runtime preloaded.
if(TARGET shm_experiment AND NOT SHM_SANITIZE)
  add_subdirectory(python)
endif()

if(SHM_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  enable_testing()
  add_subdirectory(tests)
endif()
