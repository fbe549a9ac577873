shm_add_test(test_core SOURCES test_bridge.cpp test_geometry.cpp test_raster.cpp test_rng.cpp test_size_limit.cpp test_bytes.cpp
          test_seed_mix.cpp test_number_text.cpp test_atomic_file.cpp test_progress.cpp test_input_file.cpp test_quote.cpp
          test_output_dir.cpp DEPS shm::core)
