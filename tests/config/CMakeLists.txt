shm_add_test(test_config SOURCES test_load.cpp test_reader.cpp DEPS shm::config)
