#include "traffic/incident.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

using namespace shm;
using namespace shm::traffic;

namespace {

// Two corridors over one 800 m bridge edge each, with 20 m approaches and 2 lanes.
struct World {
  std::vector<RoadEdge> roads;
  std::vector<BridgeRoute> routes;
  World() {
    for (const char* d : {"E", "W"}) {
      const std::string b = std::string(d) + "_bridge", in = std::string(d) + "_in", out = std::string(d) + "_out";
      roads.push_back({in, "a", "b", 2, 20.0, {b}, {}});
      roads.push_back({b, "b", "c", 2, 800.0, {out}, {}});
      roads.push_back({out, "c", "d", 2, 20.0, {}, {}});
      BridgeRoute r;
      r.id = std::string("shm.r") + (d[0] == 'E' ? "0" : "1");
      r.edges = {in, b, out};
      r.first_bridge = r.last_bridge = 1;
      r.lanes = r.entry_lanes = 2;
      routes.push_back(r);
    }
  }
};

}  // namespace

TEST_CASE("incidents: seeded places, start times and durations within their ranges", "[traffic]") {
  const World w;
  config::TrafficConfig cfg;
  cfg.incidents = 5;
  cfg.density = config::Density::High;
  const StopPlan a(w.routes, w.roads, cfg, 300.0, 7), b(w.routes, w.roads, cfg, 300.0, 7), c(w.routes, w.roads, cfg, 300.0, 8);
  REQUIRE(a.incidents().size() == 5);
  std::set<std::string> ids;
  for (size_t i = 0; i < a.incidents().size(); ++i) {
    const TrafficStop& s = a.incidents()[i];
    CHECK(s.time_s >= 300.0);
    CHECK(s.time_s <= 300.0 + cfg.incident_window_s);
    CHECK(s.duration_s >= cfg.incident_min_s);
    CHECK(s.duration_s <= cfg.incident_max_s);
    CHECK((s.edge == "E_bridge" || s.edge == "W_bridge"));
    CHECK(s.route == (s.edge == "E_bridge" ? "shm.r0.deck" : "shm.r1.deck"));
    CHECK(s.pos_m > 5.0);
    CHECK(s.pos_m < 795.0);
    CHECK((s.lane == 0 || s.lane == 1));
    if (i > 0) CHECK(s.time_s >= a.incidents()[i - 1].time_s);
    ids.insert(s.id);
    CHECK(s.id == b.incidents()[i].id);
    CHECK(s.pos_m == b.incidents()[i].pos_m);
    CHECK(s.time_s == b.incidents()[i].time_s);
  }
  CHECK(ids.size() == 5);
  CHECK(a.incidents()[0].time_s != c.incidents()[0].time_s);  // another seed, another plan
  CHECK_FALSE(a.empty());
  cfg.incidents = 0;
  CHECK(StopPlan(w.routes, w.roads, cfg, 300.0, 7).empty());
}

TEST_CASE("incidents are placed once, at their time", "[traffic]") {
  const World w;
  config::TrafficConfig cfg;
  cfg.incidents = 3;
  StopPlan p(w.routes, w.roads, cfg, 0.0, 3);
  const std::vector<TrafficStop> all = p.incidents();
  CHECK(p.due(all[0].time_s - 0.5).empty());
  const std::vector<TrafficStop> first = p.due(all[0].time_s);
  REQUIRE_FALSE(first.empty());
  CHECK(first[0].id == all[0].id);
  CHECK(p.due(1e6).size() == 3 - first.size());
  CHECK(p.due(2e6).empty());
}

TEST_CASE("density jam: a red phase at every exit lane every cycle, offsets seeded per corridor", "[traffic]") {
  const World w;
  config::TrafficConfig cfg;
  cfg.density = config::Density::Jam;
  StopPlan p(w.routes, w.roads, cfg, 300.0, 5);
  REQUIRE_FALSE(p.empty());
  CHECK(p.incidents().empty());
  std::vector<TrafficStop> reds = p.due(cfg.jam_cycle_s - 1e-9);  // the first red of each corridor
  REQUIRE(reds.size() == 4);                                       // 2 corridors x 2 lanes
  for (const TrafficStop& s : reds) {
    CHECK(s.duration_s == cfg.jam_red_s);
    CHECK(s.route.ends_with(".exit"));
    CHECK((s.edge == "E_out" || s.edge == "W_out"));
    CHECK(s.pos_m == 10.0);
    CHECK(s.id.starts_with("shm.red0."));
  }
  const std::vector<TrafficStop> next = p.due(2 * cfg.jam_cycle_s - 1e-9);
  REQUIRE(next.size() == 4);
  for (const TrafficStop& s : next) {
    CHECK(s.id.starts_with("shm.red1."));
    const auto same = std::find_if(reds.begin(), reds.end(), [&](const TrafficStop& r) { return r.route == s.route && r.lane == s.lane; });
    REQUIRE(same != reds.end());
    CHECK(s.time_s == Approx(same->time_s + cfg.jam_cycle_s));
  }
  cfg.density = config::Density::High;
  CHECK(StopPlan(w.routes, w.roads, cfg, 300.0, 5).empty());
}
