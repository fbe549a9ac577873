shm_add_test(test_detect
  SOURCES test_canny.cpp test_matching.cpp test_synthetic.cpp test_dataset.cpp test_evaluate.cpp
  DEPS shm::detect)
