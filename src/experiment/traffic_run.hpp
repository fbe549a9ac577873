#pragma once
// A traffic-only run: drive the chosen traffic source for a span of simulated time and
// record how much of the deck the vehicles occupy. The inspection episode builds on it.

#include "config/settings.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace shm::experiment {

struct TrafficRunStats {
  std::string net;                  ///< SUMO net the run used
  std::string backend;              ///< libsumo, traci, fcd or none
  std::string density;              ///< none, low, medium, high
  int cars = -1;                    ///< fixed vehicle count, -1 when density-driven
  double duration_s = 0.0;          ///< simulated survey time after warm-up, s
  long steps = 0;                   ///< SUMO steps sampled
  double mean_vehicles_on_deck = 0.0;
  int min_vehicles_on_deck = 0;
  int max_vehicles_on_deck = 0;
  double mean_occupancy = 0.0;      ///< mean share of the deck area under vehicles, 0..1
  double max_occupancy = 0.0;
  double mean_cells_with_traffic = 0.0; ///< mean share of survey cells with traffic present (s_t = 1)
  double deck_length_m = 0.0, deck_breadth_m = 0.0, deck_area_m2 = 0.0;
  int bridge_lanes = 0;
  double wall_time_s = 0.0;         ///< real time the run took, s
};

/// Runs `settings.traffic` on `net` for `duration_s` simulated seconds after warm-up.
/// `showProgress` draws a progress line on stderr.
TrafficRunStats runTraffic(const config::Settings& settings, const std::string& net, double duration_s,
                           bool showProgress);

/// The summary.json object of one run.
nlohmann::json toJson(const TrafficRunStats& s);

}  // namespace shm::experiment
