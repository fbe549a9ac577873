shm_add_test(test_traffic
  SOURCES test_traffic_source.cpp test_bridge_geometry.cpp test_occupancy.cpp
  DEPS shm::traffic)
