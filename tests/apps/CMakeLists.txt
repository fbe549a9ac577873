shm_add_test(test_apps SOURCES test_shm_cosim.cpp DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(test_apps PRIVATE SHM_COSIM="$<TARGET_FILE:shm_cosim>")
add_dependencies(test_apps shm_cosim)

shm_add_test(test_shm_train SOURCES test_shm_train.cpp DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(test_shm_train PRIVATE SHM_TRAIN="$<TARGET_FILE:shm_train>")
add_dependencies(test_shm_train shm_train)
