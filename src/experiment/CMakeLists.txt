find_package(OpenCV REQUIRED COMPONENTS core imgproc videoio)

shm_add_module(experiment
  SOURCES settings.cpp failure.cpp training_folder.cpp sweep.cpp run_sweep.cpp traffic_run.cpp inspection_run.cpp recorder.cpp env_factory.cpp plot.cpp
          training_run.cpp gui_view.cpp traffic_mix.cpp report.cpp claims.cpp results_report.cpp twin_campaign.cpp twin_report.cpp
          paired.cpp run_spec.cpp teacher.cpp
  PUBLIC_DEPS shm::config shm::rl shm::env shm::dist shm::twin nlohmann_json::nlohmann_json
  PRIVATE_DEPS shm::core shm::traffic shm::traffic_sumo shm::deck shm::detect ${OpenCV_LIBS})
target_compile_definitions(shm_experiment PRIVATE SHM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SHM_VERSION="${PROJECT_VERSION}")
