# The bridge's digital twin: crack growth between surveys, tracking, and the GeoPackage store; the
# only user of SQLite.
find_package(SQLite3 REQUIRED)
shm_add_module(twin
  SOURCES growth.cpp tracking.cpp geopackage.cpp run_folder.cpp store.cpp
  PUBLIC_DEPS shm::core shm::config shm::deck shm::geo
  PRIVATE_DEPS SQLite::SQLite3 nlohmann_json::nlohmann_json)
