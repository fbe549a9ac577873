shm_add_test(test_experiment SOURCES test_sweep.cpp test_output_dir.cpp test_traffic_run.cpp test_inspection_run.cpp test_plot.cpp test_run_sweep.cpp
          test_training_run.cpp test_settings.cpp
  DEPS shm::experiment shm::deck)
