shm_add_module(core
  SOURCES bridge.cpp geometry.cpp raster.cpp rng.cpp progress.cpp size_limit.cpp number_text.cpp atomic_file.cpp checker.cpp
          input_file.cpp quote.cpp stderr_capture.cpp output_dir.cpp remove_on_signal.cpp file_lock.cpp
  PUBLIC_DEPS Eigen3::Eigen)
# The output manifest names the version that wrote a folder.
target_compile_definitions(shm_core PRIVATE SHM_VERSION="${PROJECT_VERSION}")
