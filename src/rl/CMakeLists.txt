shm_add_module(rl
  SOURCES conformance.cpp gae.cpp buffer.cpp
  PUBLIC_DEPS shm::nn shm::config Eigen3::Eigen)
