# Traffic layer: TrafficSource and its backends, bridge geometry, occupancy. Only sumo/ sees SUMO,
# and SUMO stays a private dependency.
shm_add_module(traffic
  SOURCES traffic_source.cpp bridge_geometry.cpp occupancy.cpp xml_scan.cpp net_file.cpp net_location.cpp flows.cpp
          fcd_replay.cpp traffic.cpp sumo/libsumo_source.cpp sumo/traci_source.cpp
  PUBLIC_DEPS shm::core shm::config
  PRIVATE_DEPS SUMO::libsumocpp SUMO::libtracicpp)
# SUMO's data directory (schemas, vType defaults) for runs started without SUMO_HOME.
get_filename_component(SHM_SUMO_HOME "${SUMO_DIR}" DIRECTORY)
target_compile_definitions(shm_traffic PRIVATE SHM_SUMO_HOME="${SHM_SUMO_HOME}")
