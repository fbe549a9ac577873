# Sources that need no SUMO, scripted or from inline files.
shm_add_test(test_traffic
  SOURCES test_traffic_source.cpp test_bridge_geometry.cpp test_occupancy.cpp test_xml_scan.cpp
          test_net_file.cpp test_net_location.cpp test_flows.cpp test_incident.cpp test_fcd_replay.cpp test_recorded.cpp test_continuing.cpp test_run_ahead.cpp
  DEPS shm::traffic)

# The SUMO clients, the net reader and the factory, against small nets netconvert builds.
if(SHM_WITH_SUMO)
  shm_add_test(test_traffic_sumo
    SOURCES test_traffic.cpp sumo/test_deck_search.cpp sumo/test_sumo_source.cpp sumo/test_traci_client.cpp
            sumo/test_step_watchdog.cpp sumo/test_sumo_process.cpp
    DEPS shm::traffic_sumo)
endif()
