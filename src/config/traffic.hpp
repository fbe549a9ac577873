#pragma once
// Traffic settings: how SUMO is driven and how vehicles become deck occupancy.

#include <array>
#include <string>
#include <vector>

namespace shm::config {

enum class Density { None, Low, Medium, High, Jam };
enum class TrafficBackend { Libsumo, Traci, Fcd, None };
enum class RunAheadMode { Auto, On, Off };

/// Share of each SUMO vehicle class in generated flows; normalised at use, must not all be 0.
struct VehicleMix {
  double passenger = 0.80;  ///< SUMO default passenger car, 5 m x 1.8 m
  double van = 0.10;        ///< SUMO "delivery", 6.5 m x 2.16 m
  double truck = 0.07;      ///< SUMO "truck", 7.1 m x 2.4 m
  double bus = 0.03;        ///< SUMO "bus", 12 m x 2.5 m
};

struct TrafficConfig {
  Density density = Density::High;             ///< flow level when no fixed count is set
  /// veh/h per lane and direction for none/low/medium/high/jam. 1,800 veh/h/lane is near the
  /// capacity of a freeway lane (HCM 2010: ~2,000-2,400 pc/h/ln), 900 a busy daytime level
  /// and 300 light night traffic. Jam adds a signal at every deck exit (jam_red_s of every
  /// jam_cycle_s), whose green share passes ~900 veh/h/lane: 1,000 is just above that capacity.
  std::array<double, 5> flow_per_lane_vph = {0.0, 300.0, 900.0, 1800.0, 1000.0};
  double jam_cycle_s = 300.0;                  ///< density jam: signal cycle at each deck exit, s
  double jam_red_s = 150.0;                    ///< density jam: red time per cycle, s (> Alg. 1's delta pauses, so queues outlast them)
  VehicleMix mix;
  int fixed_count = -1;                        ///< vehicles kept on the deck; -1 = use density (paper: 2 cars)
  double step_length_s = 0.5;                  ///< SUMO step, s
  double warmup_s = 300.0;                     ///< simulated time before the survey starts, s
  double max_speed_mps = 27.78;                ///< speed limit on generated routes' vehicles, m/s (100 km/h)
  TrafficBackend backend = TrafficBackend::Libsumo;
  bool gui = false;                            ///< with backend traci: run sumo-gui instead of sumo
  std::string fcd_input;                       ///< FCD XML to replay when backend = fcd
  std::string fcd_output;                      ///< if set, SUMO writes FCD here
  std::vector<std::string> bridge_edges;       ///< empty: edges typed/tagged bridge, else all non-internal
  double shoulder_m = 1.0;                     ///< deck margin added around the lane polygons, m
  double occupancy_resolution_m = 0.5;         ///< deck raster pixel size for occupancy, m
  int port = 0;                                ///< TraCI port; 0 = pick a free loopback port
  /// s SUMO may take per step asked (start and route loading count 10 steps) before the run ends
  /// as hung; 0 = no limit
  double step_timeout_s = 60.0;
  int incidents = 0;                           ///< vehicles stopped in their deck lane per episode (Sec. V: breakdowns)
  double incident_min_s = 60.0;                ///< shortest incident, s (traffic.incident_duration_s.min)
  double incident_max_s = 300.0;               ///< longest incident, s (traffic.incident_duration_s.max)
  double incident_window_s = 300.0;            ///< incidents start within this many s after warm-up, s
  /// SUMO steps ahead of the env in a thread of its own (traffic/run_ahead.hpp): auto = when a
  /// core is free for it; never with gui or fcd_output, which need SUMO in the loop
  RunAheadMode run_ahead = RunAheadMode::Auto;
  int run_ahead_steps = 32;                    ///< snapshots that may wait, steps (4 moves of 8 steps; ~48 KB each at 428 vehicles)
};

/// Lower-case name of a density, as on the command line.
const char* toString(Density d);
/// Every density's name, in Density order: the allowed values of traffic.density.
const std::vector<std::string>& densityNames();
const char* toString(TrafficBackend b);
const char* toString(RunAheadMode m);

}  // namespace shm::config
