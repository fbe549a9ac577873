shm_add_test(test_detect
  SOURCES test_canny.cpp
  DEPS shm::detect)
