#include <catch2/catch.hpp>

#include "experiment/traffic_run.hpp"

using namespace shm;

namespace {
const std::string kBridge = std::string(SHM_SOURCE_DIR) + "/sumo_scenarios/bridge/bridge.net.xml";
}

TEST_CASE("a traffic run on the shipped bridge reports its deck and vehicles", "[experiment]") {
  config::Settings s;
  s.traffic.warmup_s = 120;
  s.traffic.density = config::Density::Medium;
  auto r = experiment::runTraffic(s, kBridge, 10.0, false);
  CHECK(r.steps == 20);
  CHECK(r.duration_s == Approx(10.0));
  CHECK(r.deck_breadth_m == Approx(600.0).margin(1.0));
  CHECK(r.deck_length_m == Approx(800.0).margin(3.0));
  CHECK(r.mean_vehicles_on_deck > 50);
  CHECK(r.mean_occupancy > 0.0);
  CHECK(r.mean_occupancy < 0.2);
  CHECK(r.min_vehicles_on_deck <= r.max_vehicles_on_deck);
  auto j = experiment::toJson(r);
  CHECK(j.at("density") == "medium");
  CHECK(j.at("cars") == -1);
}

TEST_CASE("a fixed-count run keeps exactly that many vehicles on the deck", "[experiment]") {
  config::Settings s;
  s.traffic.warmup_s = 30;
  s.traffic.fixed_count = 2;
  auto r = experiment::runTraffic(s, kBridge, 60.0, false);
  CHECK(r.min_vehicles_on_deck == 2);
  CHECK(r.max_vehicles_on_deck == 2);
  CHECK(r.mean_vehicles_on_deck == Approx(2.0));
}

TEST_CASE("a traffic run checks its grid and occupancy raster against the limits before it counts", "[experiment]") {
  using Catch::Matchers::Contains;
  config::Settings s;
  s.traffic.warmup_s = 1;
  s.traffic.density = config::Density::None;
  SECTION("a footprint too small for the deck gives a grid over limits.max_grid_cells") {
    s.uav.scan_range_m = 0.01;
    CHECK_THROWS_WITH(experiment::runTraffic(s, kBridge, 1.0, false),
                      Contains("uav.scan_range_m") && Contains("limits.max_grid_cells"));
  }
  SECTION("a resolution too fine for the deck gives a raster over limits.max_raster_mb") {
    s.traffic.occupancy_resolution_m = 1e-4;
    CHECK_THROWS_WITH(experiment::runTraffic(s, kBridge, 1.0, false),
                      Contains("traffic.occupancy_resolution_m") && Contains("limits.max_raster_mb"));
  }
}
