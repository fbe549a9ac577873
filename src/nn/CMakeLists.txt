shm_add_module(nn
  SOURCES init.cpp dense.cpp conv2d.cpp pool.cpp loss.cpp sequential.cpp adam.cpp param_file.cpp models.cpp train.cpp
  PUBLIC_DEPS shm::core Eigen3::Eigen)
