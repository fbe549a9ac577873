# Thin mains: command line into the experiment module.

# shm_bench collects every bench/bench_*.cpp; each registers its benchmarks by name.
file(GLOB SHM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
add_executable(shm_bench ${SHM_BENCH_SOURCES})
target_include_directories(shm_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set(SHM_BENCH_MODULES core config traffic deck nn detect rl env experiment)
foreach(module ${SHM_BENCH_MODULES})
  if(TARGET shm_${module})
    target_link_libraries(shm_bench PRIVATE shm::${module})
  endif()
endforeach()
target_link_libraries(shm_bench PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(shm_bench PRIVATE SHM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
shm_set_warnings(shm_bench)
