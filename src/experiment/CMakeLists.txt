shm_add_module(experiment
  SOURCES output_dir.cpp sweep.cpp traffic_run.cpp
  PUBLIC_DEPS shm::config nlohmann_json::nlohmann_json
  PRIVATE_DEPS shm::core shm::traffic)
