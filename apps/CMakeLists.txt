# Thin mains: command line into the experiment module (which needs SUMO: SHM_WITH_SUMO). cli.cpp:
# what every tool does with its command line and its failures.
add_library(shm_apps_cli STATIC cli.cpp)
target_link_libraries(shm_apps_cli PUBLIC CLI11::CLI11 shm::config PRIVATE shm::core)
target_compile_definitions(shm_apps_cli PRIVATE SHM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
shm_set_warnings(shm_apps_cli)

if(TARGET shm_experiment)
add_executable(shm_cosim shm_cosim.cpp)
target_link_libraries(shm_cosim PRIVATE shm_apps_cli shm::experiment shm::dist)
target_compile_definitions(shm_cosim PRIVATE SHM_VERSION="${PROJECT_VERSION}" SHM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
shm_set_warnings(shm_cosim)

# The bridge's digital twin: survey campaigns, ingest and change reports in one GeoPackage. The
# library target shm_twin is taken, hence OUTPUT_NAME.
add_executable(app_shm_twin shm_twin.cpp)
set_target_properties(app_shm_twin PROPERTIES OUTPUT_NAME shm_twin)
target_link_libraries(app_shm_twin PRIVATE shm_apps_cli shm::experiment shm::twin shm::dist)
target_compile_definitions(app_shm_twin PRIVATE SHM_VERSION="${PROJECT_VERSION}")
shm_set_warnings(app_shm_twin)

# The results tables and claims from the sweeps' summaries (scripts/make_results.sh).
add_executable(shm_report shm_report.cpp)
target_link_libraries(shm_report PRIVATE shm_apps_cli shm::experiment)
target_compile_definitions(shm_report PRIVATE SHM_VERSION="${PROJECT_VERSION}")
shm_set_warnings(shm_report)

# shm_bench collects every bench/bench_*.cpp; each registers its benchmarks by name.
file(GLOB SHM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
add_executable(shm_bench ${SHM_BENCH_SOURCES})
target_include_directories(shm_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set(SHM_BENCH_MODULES core config traffic traffic_sumo deck nn detect rl env experiment)
foreach(module ${SHM_BENCH_MODULES})
  if(TARGET shm_${module})
    target_link_libraries(shm_bench PRIVATE shm::${module})
  endif()
endforeach()
target_link_libraries(shm_bench PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(shm_bench PRIVATE SHM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(SHM_WITH_MPI)  # bench_scale.cpp starts shm_train on 1 and 2 ranks through the launcher
  target_compile_definitions(shm_bench PRIVATE SHM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
shm_set_warnings(shm_bench)
endif()

# Detector tools (arrive with src/detect). The library target shm_detect is taken, hence OUTPUT_NAME.
foreach(tool shm_detect shm_train_cnn)
  if(TARGET shm::detect AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}.cpp)
    add_executable(app_${tool} ${tool}.cpp)
    set_target_properties(app_${tool} PROPERTIES OUTPUT_NAME ${tool})
    target_link_libraries(app_${tool} PRIVATE shm_apps_cli shm::detect shm::rl nlohmann_json::nlohmann_json)
    target_compile_definitions(app_${tool} PRIVATE SHM_VERSION="${PROJECT_VERSION}" SHM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    shm_set_warnings(app_${tool})
  endif()
endforeach()

# PPO training (Table II learner on the inspection env).
if(TARGET shm_experiment AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/shm_train.cpp)
  add_executable(shm_train shm_train.cpp)
  target_link_libraries(shm_train PRIVATE shm_apps_cli shm::experiment shm::rl shm::dist shm::env shm::traffic shm::detect)
  target_compile_definitions(shm_train PRIVATE SHM_VERSION="${PROJECT_VERSION}" SHM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  shm_set_warnings(shm_train)
endif()

# shm_bench's scale and memory figures run the tools themselves.
if(TARGET shm_train)
  add_dependencies(shm_bench shm_train shm_cosim)
endif()
