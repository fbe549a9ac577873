# Traffic layer. shm_traffic: the TrafficSource interface and every source that needs no SUMO
# (none, FCD replay, recorded, continuing), footprints, occupancy, flows; no SUMO.
shm_add_module(traffic
  SOURCES traffic_source.cpp bridge_geometry.cpp occupancy.cpp xml_scan.cpp net_file.cpp net_location.cpp flows.cpp incident.cpp
          fcd_replay.cpp recorded.cpp continuing.cpp run_ahead.cpp
  PUBLIC_DEPS shm::core shm::config Threads::Threads)

# shm_traffic_sumo: the libsumo and TraCI clients behind one seam (sumo/) and the factory that makes
# every configured source; SUMO stays a private dependency.
if(SHM_WITH_SUMO)
  shm_add_module(traffic_sumo
    SOURCES traffic.cpp sumo/sumo_call.cpp sumo/deck_search.cpp sumo/net_reader.cpp sumo/fixed_count.cpp
            sumo/sumo_source.cpp sumo/libsumo_client.cpp sumo/traci_client.cpp sumo/sumo_process.cpp sumo/step_watchdog.cpp sumo/gui_canvas.cpp
    PUBLIC_DEPS shm::traffic
    PRIVATE_DEPS SUMO::libsumocpp SUMO::libtracicpp)
  # SUMO's data directory (schemas, vType defaults) for runs started without SUMO_HOME.
  get_filename_component(SHM_SUMO_HOME "${SUMO_DIR}" DIRECTORY)
  target_compile_definitions(shm_traffic_sumo PRIVATE SHM_SUMO_HOME="${SHM_SUMO_HOME}")
endif()
