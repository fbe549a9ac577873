shm_add_module(config
  SOURCES reader.cpp checker.cpp load.cpp
  PUBLIC_DEPS shm::core
  PRIVATE_DEPS yaml-cpp)
