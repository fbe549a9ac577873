#include "experiment/traffic_run.hpp"

#include "core/progress.hpp"
#include "deck/deck_model.hpp"
#include "traffic/occupancy.hpp"
#include "traffic/traffic.hpp"

#include <chrono>
#include <cmath>

namespace shm::experiment {

TrafficRunStats runTraffic(const config::Settings& s, const std::string& net, double duration_s, bool showProgress) {
  const auto wallStart = std::chrono::steady_clock::now();
  traffic::Traffic traffic = traffic::makeTraffic(s.traffic, {net, s.seed, {}});
  traffic::Occupancy occ =
      traffic::checkedOccupancy(traffic.geometry, s.traffic.occupancy_resolution_m, s.limits.max_raster_mb, "traffic");
  // The grid the env would survey, so s_t here counts the cells the UAV flies.
  const deck::Grid grid = deck::surveyGrid(traffic.geometry, s.deck, s.uav, s.camera, s.limits);
  const double cell = grid.cell_m;
  const int cols = grid.cols;
  const int rows = grid.rows;

  TrafficRunStats r;
  r.net = net;
  r.backend = config::toString(s.traffic.backend);
  r.density = config::toString(s.traffic.density);
  r.cars = s.traffic.fixed_count;
  r.deck_length_m = traffic.geometry.length;
  r.deck_breadth_m = traffic.geometry.breadth;
  r.deck_area_m2 = double(core::countSet(occ.deck())) * std::pow(s.traffic.occupancy_resolution_m, 2);
  r.bridge_lanes = int(traffic.geometry.lanes.size());
  r.min_vehicles_on_deck = INT32_MAX;

  traffic::TrafficStats stats;
  double cellsWithTraffic = 0.0;
  const double step = traffic.source->stepLength();
  core::Progress progress("traffic", duration_s, !showProgress);
  while (traffic.source->time() + 0.5 * step < duration_s) {
    traffic.source->advance(step);
    occ.update(traffic.source->footprints());
    stats.add(occ);
    const int n = int(occ.vehicles());
    r.min_vehicles_on_deck = std::min(r.min_vehicles_on_deck, n);
    r.max_vehicles_on_deck = std::max(r.max_vehicles_on_deck, n);
    r.max_occupancy = std::max(r.max_occupancy, occ.fraction());
    int busy = 0;
    for (auto c : occ.cells(cell, cols, rows)) busy += c;
    cellsWithTraffic += double(busy) / double(cols * rows);
    progress.update(traffic.source->time(), std::to_string(n) + " vehicles on deck");
  }
  progress.finish();
  r.steps = long(stats.samples());
  r.duration_s = traffic.source->time();
  r.mean_vehicles_on_deck = stats.meanVehicles();
  r.mean_occupancy = stats.meanOccupancy();
  r.mean_cells_with_traffic = r.steps ? cellsWithTraffic / double(r.steps) : 0.0;
  if (r.steps == 0) r.min_vehicles_on_deck = 0;
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return r;
}

nlohmann::json toJson(const TrafficRunStats& s) {
  return {{"net", s.net},
          {"backend", s.backend},
          {"density", s.density},
          {"cars", s.cars},
          {"duration_s", s.duration_s},
          {"steps", s.steps},
          {"mean_vehicles_on_deck", s.mean_vehicles_on_deck},
          {"min_vehicles_on_deck", s.min_vehicles_on_deck},
          {"max_vehicles_on_deck", s.max_vehicles_on_deck},
          {"mean_occupancy", s.mean_occupancy},
          {"max_occupancy", s.max_occupancy},
          {"mean_cells_with_traffic", s.mean_cells_with_traffic},
          {"deck_length_m", s.deck_length_m},
          {"deck_breadth_m", s.deck_breadth_m},
          {"deck_area_m2", s.deck_area_m2},
          {"bridge_lanes", s.bridge_lanes},
          {"wall_time_s", s.wall_time_s}};
}

}  // namespace shm::experiment
