cmake_minimum_required(VERSION 3.20)
project(shm_traffic VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SHM_BUILD_TESTS "Build the Catch2 test suite" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ShmHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(SUMO REQUIRED CONFIG PATHS /usr/share/sumo/cmake)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Where the shipped scenarios and configs live; tests and apps find them through this.
set(SHM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(src)
add_subdirectory(apps)

if(SHM_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  enable_testing()
  add_subdirectory(tests)
endif()
