shm_add_module(core
  SOURCES bridge.cpp geometry.cpp raster.cpp rng.cpp progress.cpp size_limit.cpp number_text.cpp atomic_file.cpp checker.cpp input_file.cpp quote.cpp stderr_capture.cpp
  PUBLIC_DEPS Eigen3::Eigen)
