shm_add_test(test_rl
  SOURCES test_conformance.cpp test_seeds.cpp test_gae.cpp test_buffer.cpp
  DEPS shm::rl)
