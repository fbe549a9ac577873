shm_add_module(config
  SOURCES reader.cpp load.cpp
  PUBLIC_DEPS shm::core
  PRIVATE_DEPS yaml-cpp)
