find_package(SQLite3 REQUIRED)
shm_add_test(test_twin
  SOURCES test_growth.cpp test_tracking.cpp test_store.cpp test_geopackage.cpp
  DEPS shm::twin SQLite::SQLite3 nlohmann_json::nlohmann_json)
