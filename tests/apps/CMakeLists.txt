shm_add_test(test_apps SOURCES test_shm_cosim.cpp DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(test_apps PRIVATE SHM_COSIM="$<TARGET_FILE:shm_cosim>")
add_dependencies(test_apps shm_cosim)

shm_add_test(test_shm_train SOURCES test_shm_train.cpp DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(test_shm_train PRIVATE SHM_TRAIN="$<TARGET_FILE:shm_train>")
add_dependencies(test_shm_train shm_train)

shm_add_test(test_shm_report SOURCES test_shm_report.cpp DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(test_shm_report PRIVATE SHM_COSIM="$<TARGET_FILE:shm_cosim>" SHM_REPORT="$<TARGET_FILE:shm_report>")
add_dependencies(test_shm_report shm_cosim shm_report)

shm_add_test(test_cli SOURCES test_cli.cpp DEPS shm_apps_cli shm::core)
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/apps)

shm_add_test(test_shm_detect SOURCES test_shm_detect.cpp)
target_compile_definitions(test_shm_detect PRIVATE SHM_DETECT="$<TARGET_FILE:app_shm_detect>")
add_dependencies(test_shm_detect app_shm_detect)

# A full disk at every output site (write_fault.cpp through LD_PRELOAD, which a sanitized build's
# runtime does not allow in front of it).
if(NOT SHM_SANITIZE)
  add_library(shm_write_fault MODULE write_fault.cpp)
  target_link_libraries(shm_write_fault PRIVATE ${CMAKE_DL_LIBS})
  shm_add_test(test_write_faults SOURCES test_write_faults.cpp)
  target_compile_definitions(test_write_faults PRIVATE SHM_WRITE_FAULT="$<TARGET_FILE:shm_write_fault>"
    SHM_COSIM="$<TARGET_FILE:shm_cosim>" SHM_REPORT="$<TARGET_FILE:shm_report>" SHM_TRAIN="$<TARGET_FILE:shm_train>"
    SHM_TRAIN_CNN="$<TARGET_FILE:app_shm_train_cnn>" SHM_DETECT="$<TARGET_FILE:app_shm_detect>")
  add_dependencies(test_write_faults shm_write_fault shm_cosim shm_report shm_train app_shm_train_cnn app_shm_detect)
endif()

shm_add_test(test_shm_twin SOURCES test_shm_twin.cpp DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(test_shm_twin PRIVATE SHM_TWIN="$<TARGET_FILE:app_shm_twin>")
add_dependencies(test_shm_twin app_shm_twin)
