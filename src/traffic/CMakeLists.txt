# Traffic layer: TrafficSource and its backends, bridge geometry, occupancy. Only sumo/ sees SUMO.
shm_add_module(traffic
  SOURCES traffic_source.cpp bridge_geometry.cpp occupancy.cpp
  PUBLIC_DEPS shm::core)
