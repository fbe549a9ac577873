shm_add_test(test_env
  SOURCES test_action.cpp test_rules.cpp test_observation.cpp test_detection_log.cpp test_metrics.cpp
          test_vehicles.cpp test_traffic_feed.cpp test_inspection_env.cpp test_lawnmower.cpp test_run_episode.cpp
  DEPS shm::env)
