shm_add_module(core
  SOURCES geometry.cpp raster.cpp rng.cpp progress.cpp
  PUBLIC_DEPS Eigen3::Eigen)
