shm_add_test(test_env
  SOURCES test_action.cpp test_rules.cpp test_observation.cpp test_detection_log.cpp test_metrics.cpp
          test_vehicles.cpp test_inspection_env.cpp test_lawnmower.cpp test_greedy.cpp test_oracle.cpp test_run_episode.cpp
  DEPS shm::env)
if(SHM_WITH_SUMO)  # live SUMO traffic
  shm_add_test(test_env_sumo SOURCES test_run_episode_sumo.cpp DEPS shm::env shm::traffic_sumo)
endif()
