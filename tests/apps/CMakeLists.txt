shm_add_test(test_apps SOURCES test_shm_cosim.cpp DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(test_apps PRIVATE SHM_COSIM="$<TARGET_FILE:shm_cosim>")
add_dependencies(test_apps shm_cosim)
