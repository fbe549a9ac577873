shm_add_test(test_traffic
  SOURCES test_traffic_source.cpp test_bridge_geometry.cpp test_occupancy.cpp test_xml_scan.cpp
          test_net_file.cpp test_net_location.cpp test_flows.cpp test_fcd_replay.cpp test_traffic.cpp
          sumo/test_libsumo_source.cpp sumo/test_traci_source.cpp
  DEPS shm::traffic)
