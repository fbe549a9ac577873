#include "traffic/sumo/sumo_source.hpp"

#include "core/error.hpp"
#include "traffic/fcd_replay.hpp"
#include "traffic/occupancy.hpp"
#include "traffic/sumo/net_reader.hpp"
#include "../test_nets.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <numbers>
#include <set>

using namespace shm;
namespace tt = shm::traffic::test;

namespace {

config::TrafficConfig shortRun() {
  config::TrafficConfig cfg;
  cfg.warmup_s = 60.0;
  return cfg;
}

// Mean vehicles on the deck and mean occupancy over `seconds` after warm-up.
std::pair<double, double> meanTraffic(const std::string& net, config::TrafficConfig cfg, double seconds) {
  auto src = traffic::sumo::startEmbedded(cfg, {net, 7, {}});
  traffic::Occupancy occ(src->geometry(), 0.5);
  traffic::TrafficStats stats;
  while (src->time() < seconds) {
    src->advance(1.0);
    occ.update(src->footprints());
    stats.add(occ);
  }
  return {stats.meanVehicles(), stats.meanOccupancy()};
}

}  // namespace

TEST_CASE("bridge geometry of a straight net: typed bridge edges, length, breadth", "[traffic]") {
  const auto dir = tt::freshDir("straight");
  const auto bridge = traffic::sumo::readBridgeNet(tt::straightBridgeNet(dir), {}, 1.0);
  CHECK(bridge.bridge_edges == std::vector<std::string>{"bc", "cb"});
  const auto& g = bridge.geometry;
  CHECK(std::abs(g.frame.angle) < 1e-9);
  CHECK(g.length == Approx(402.0).margin(1.0));  // 400 m lanes + shoulder at both ends
  CHECK(g.breadth == Approx(4 * 3.2 + 2.0).margin(1e-6));
  CHECK(g.lanes.size() == 4);
}

TEST_CASE("bridge geometry of a 45-degree net follows the diagonal", "[traffic]") {
  const auto dir = tt::freshDir("diagonal");
  const double s = 300 * std::sqrt(0.5);
  const std::string p = std::to_string(s), q = std::to_string(2 * s);
  const auto net = tt::netconvert(dir, "<node id='a' x='0' y='0'/><node id='b' x='" + p + "' y='" + p + "'/><node id='c' x='" + q + "' y='" + q + "'/>",
                                  "<edge id='ab' from='a' to='b' numLanes='1'/><edge id='bc' from='b' to='c' numLanes='1'>"
                                  "<param key='bridge' value='true'/></edge>");
  const auto bridge = traffic::sumo::readBridgeNet(net, {}, 0.0);
  CHECK(bridge.bridge_edges == std::vector<std::string>{"bc"});  // tagged by parameter
  CHECK(bridge.geometry.frame.angle == Approx(std::numbers::pi / 4).margin(1e-4));  // net coordinates have 2 decimals
  CHECK(bridge.geometry.length == Approx(300.0).margin(1.0));
  CHECK(bridge.geometry.breadth == Approx(3.2).margin(1e-6));
}

TEST_CASE("bridge geometry of a curved net: axis along the chord, breadth holds the arc", "[traffic]") {
  const auto dir = tt::freshDir("curved");
  // One edge along a 30-degree arc of radius 1000 m (chord 517.6 m along x, sagitta 34.1 m).
  std::string shape;
  for (int i = 0; i <= 30; ++i) {
    const double t = (-15.0 + i) * std::numbers::pi / 180;
    if (i) shape.push_back(' ');
    shape.append(std::to_string(1000 * std::sin(t))).append(",").append(std::to_string(1000 * std::cos(t) - 1000));
  }
  const double x = 1000 * std::sin(15 * std::numbers::pi / 180), y = 1000 * std::cos(15 * std::numbers::pi / 180) - 1000;
  const auto net = tt::netconvert(dir, "<node id='a' x='" + std::to_string(-x) + "' y='" + std::to_string(y) + "'/><node id='b' x='" +
                                           std::to_string(x) + "' y='" + std::to_string(y) + "'/>",
                                  "<edge id='ab' from='a' to='b' numLanes='1' shape='" + shape + "'/>");
  const auto g = traffic::sumo::readBridgeNet(net, {"ab"}, 0.0).geometry;
  CHECK(std::abs(g.frame.angle) < 1e-3);
  CHECK(g.length == Approx(2 * x).epsilon(0.02));
  CHECK(g.breadth == Approx(1000 * (1 - std::cos(15 * std::numbers::pi / 180)) + 3.2).epsilon(0.05));
}

TEST_CASE("a net without bridge marks uses every normal edge", "[traffic]") {
  const auto dir = tt::freshDir("untyped");
  const auto net = tt::netconvert(dir, "<node id='a' x='0' y='0'/><node id='b' x='100' y='0'/><node id='c' x='200' y='0'/>",
                                  "<edge id='ab' from='a' to='b'/><edge id='bc' from='b' to='c'/>");
  CHECK(traffic::sumo::readBridgeNet(net, {}, 0.0).bridge_edges == std::vector<std::string>{"ab", "bc"});
}

TEST_CASE("bad input: missing net, non-net file, unknown bridge edge give one-line errors", "[traffic]") {
  const auto dir = tt::freshDir("bad");
  const auto oneLine = [](const std::function<void()>& fn, const std::string& expected) {
    try {
      fn();
      FAIL("no error");
    } catch (const core::Error& e) {
      CHECK(std::string(e.what()) == expected);
      CHECK(std::string(e.what()).find('\n') == std::string::npos);
    }
  };
  const std::string missing = (dir / "missing.net.xml").string();
  oneLine([&] { traffic::sumo::startEmbedded(shortRun(), {missing, 1, {}}); }, "net: cannot read '" + missing + "': No such file or directory");
  const std::string routes = (dir / "r.rou.xml").string();
  tt::writeFile(routes, "<routes><vType id='car'/></routes>");
  oneLine([&] { traffic::sumo::startEmbedded(shortRun(), {routes, 1, {}}); }, "net: '" + routes + "' is not a SUMO network");
  {
    // A net SUMO's XML parser rejects prints its errors itself: they come folded into the one line.
    std::ifstream in(tt::straightBridgeNet(dir));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("</edge>"), 7, "</edg>");
    const std::string bad = (dir / "bad.net.xml").string();
    tt::writeFile(bad, text);
    try {
      traffic::sumo::startEmbedded(shortRun(), {bad, 1, {}});
      FAIL("no error");
    } catch (const core::Error& e) {
      const std::string msg = e.what();
      CHECK_THAT(msg, Catch::StartsWith("traffic: SUMO could not load " + bad + ": "));
      CHECK_THAT(msg, Catch::Contains("expected end of tag 'edge'"));
      CHECK(msg.find('\n') == std::string::npos);
    }
  }
  const std::string net = tt::straightBridgeNet(dir);
  auto cfg = shortRun();
  cfg.bridge_edges = {"bc", "nope"};
  oneLine([&] { traffic::sumo::startEmbedded(cfg, {net, 1, {}}); }, "net: bridge edge 'nope' is not in " + net);
  // The failed starts left no simulation open.
  CHECK_NOTHROW(traffic::sumo::startEmbedded(shortRun(), {net, 1, {}}));
}

TEST_CASE("embedded runs: vehicles and occupancy rise strictly with density", "[traffic][slow]") {
  const auto dir = tt::freshDir("density");
  const std::string net = tt::straightBridgeNet(dir);
  double lastVehicles = -1.0, lastOccupancy = -1.0;
  for (auto d : {config::Density::None, config::Density::Low, config::Density::Medium, config::Density::High}) {
    auto cfg = shortRun();
    cfg.density = d;
    const auto [vehicles, occupancy] = meanTraffic(net, cfg, 120.0);
    INFO("density " << int(d) << ": " << vehicles << " vehicles, occupancy " << occupancy);
    CHECK(vehicles > lastVehicles);
    CHECK(occupancy > lastOccupancy);
    lastVehicles = vehicles;
    lastOccupancy = occupancy;
  }
  CHECK(lastVehicles > 15.0);  // high: 4 lanes x 0.5 veh/s x ~14 s on the deck ~ 29
}

TEST_CASE("fixed count 2 keeps exactly 2 vehicles on the deck at every step after warm-up", "[traffic]") {
  const auto dir = tt::freshDir("fixed");
  auto cfg = shortRun();
  cfg.fixed_count = 2;
  auto src = traffic::sumo::startEmbedded(cfg, {tt::straightBridgeNet(dir), 3, {}});
  CHECK(src->time() == 0.0);
  CHECK(src->footprints().size() == 2);
  std::set<std::string> ids;
  for (int i = 0; i < 400; ++i) {  // 200 s: each car crosses the 400 m deck ~14 times
    src->advance(0.5);
    REQUIRE(src->footprints().size() == 2);
    for (const auto& f : src->footprints()) {
      ids.insert(f.id);
      CHECK(f.box.center.x() >= 0.0);
      CHECK(f.box.center.x() <= src->geometry().length);
    }
  }
  CHECK(ids.size() == 2);
  CHECK(src->time() == Approx(200.0));
}

TEST_CASE("fixed count on the shipped bridge: 2 cars at every step", "[traffic]") {
  const std::string net = std::string(SHM_SOURCE_DIR) + "/sumo_scenarios/bridge/bridge.net.xml";
  auto cfg = shortRun();
  cfg.fixed_count = 2;
  auto src = traffic::sumo::startEmbedded(cfg, {net, 42, {}});
  CHECK(src->geometry().length == Approx(800.0).margin(1.0));
  CHECK(src->geometry().breadth == Approx(600.0).margin(1.0));
  for (int i = 0; i < 200; ++i) {
    src->advance(0.5);
    REQUIRE(src->footprints().size() == 2);
  }
}

TEST_CASE("the shipped highway bridge runs: no flow or fixed car on its emergency-only shoulders", "[traffic]") {
  const std::string net = std::string(SHM_SOURCE_DIR) + "/sumo_scenarios/highway_bridge/highway_bridge.net.xml";
  for (const int cars : {-1, 2}) {
    auto cfg = shortRun();
    cfg.fixed_count = cars;
    auto src = traffic::sumo::startEmbedded(cfg, {net, 5, {}});
    std::size_t most = 0;
    for (int i = 0; i < 20; ++i) {
      src->advance(0.5);
      most = std::max(most, src->footprints().size());
    }
    INFO("cars " << cars);
    if (cars < 0) CHECK(most > 10);  // high density on 2 x 3 travel lanes of 800 m
    else CHECK(most == 2);
  }
}

TEST_CASE("replaying an embedded run's FCD output gives the same footprints", "[traffic]") {
  const auto dir = tt::freshDir("fcdrun");
  const std::string net = tt::straightBridgeNet(dir);
  config::TrafficConfig cfg;
  cfg.warmup_s = 30.0;
  cfg.density = config::Density::High;
  cfg.fcd_output = (dir / "run.fcd.xml").string();
  std::vector<std::vector<traffic::Footprint>> live;
  core::BridgeGeometry deck;
  {
    auto src = traffic::sumo::startEmbedded(cfg, {net, 5, {}});
    deck = src->geometry();
    live.push_back(src->footprints());
    while (src->time() < 40.0) {
      src->advance(2.0);
      live.push_back(src->footprints());
    }
  }
  traffic::FcdReplay replay(cfg.fcd_output, deck, cfg.warmup_s);
  CHECK(replay.stepLength() == cfg.step_length_s);
  size_t vehicles = 0;
  for (size_t t = 0; t < live.size(); ++t) {
    if (t) replay.advance(2.0);
    CHECK(replay.time() == Approx(2.0 * double(t)));
    const auto& got = replay.footprints();
    REQUIRE(got.size() == live[t].size());
    for (size_t i = 0; i < got.size(); ++i) {
      CHECK(got[i].id == live[t][i].id);
      CHECK(got[i].type == live[t][i].type);
      CHECK((got[i].box.center - live[t][i].box.center).norm() < 1e-4);  // FCD written with 6 decimals
      CHECK(got[i].box.heading == Approx(live[t][i].box.heading).margin(1e-5));
      CHECK(got[i].box.length == live[t][i].box.length);
      CHECK(got[i].box.width == live[t][i].box.width);
      ++vehicles;
    }
  }
  CHECK(vehicles > 100);
}

namespace {

// Mean speed of the vehicles on the deck and the share of them standing (< 1 m/s), sampled every
// second for `seconds` after warm-up.
std::pair<double, double> deckSpeeds(const std::string& net, const config::TrafficConfig& cfg, double seconds) {
  auto src = traffic::sumo::startEmbedded(cfg, {net, 3, {}});
  double speed = 0.0, standing = 0.0, n = 0.0;
  while (src->time() < seconds) {
    src->advance(1.0);
    for (const auto& f : src->footprints()) {
      speed += f.speed_mps;
      standing += f.speed_mps < 1.0 ? 1.0 : 0.0;
      n += 1.0;
    }
  }
  REQUIRE(n > 0.0);
  return {speed / n, standing / n};
}

}  // namespace

TEST_CASE("density jam puts standing queues on the deck, free flow does not", "[traffic]") {
  const auto dir = tt::freshDir("jam");
  const std::string net = tt::straightBridgeNet(dir);
  config::TrafficConfig cfg;
  cfg.warmup_s = 150.0;
  cfg.density = config::Density::High;
  const auto [free_speed, free_standing] = deckSpeeds(net, cfg, 150.0);
  cfg.density = config::Density::Jam;
  const auto [jam_speed, jam_standing] = deckSpeeds(net, cfg, 150.0);
  INFO("high: " << free_speed << " m/s, " << free_standing << " standing; jam: " << jam_speed << " m/s, " << jam_standing);
  CHECK(free_speed > 0.7 * cfg.max_speed_mps);
  CHECK(free_standing < 0.05);
  CHECK(jam_speed < 0.4 * cfg.max_speed_mps);
  CHECK(jam_standing > 0.3);
}

TEST_CASE("an incident stands in its deck lane for its drawn duration", "[traffic]") {
  const auto dir = tt::freshDir("incident");
  const std::string net = tt::straightBridgeNet(dir);
  config::TrafficConfig cfg;
  cfg.warmup_s = 30.0;
  cfg.density = config::Density::Medium;
  cfg.incidents = 1;
  cfg.incident_window_s = 5.0;
  cfg.incident_min_s = cfg.incident_max_s = 40.0;
  auto src = traffic::sumo::startEmbedded(cfg, {net, 2, {}});
  double first = -1.0, last = -1.0;
  core::Vec2 where = core::Vec2::Zero();
  while (src->time() < 90.0) {
    src->advance(1.0);
    for (const auto& f : src->footprints()) {
      if (f.id != "shm.incident0" || f.speed_mps > 0.0) continue;
      if (first < 0.0) first = src->time(), where = f.box.center;
      CHECK((f.box.center - where).norm() < 1e-6);
      last = src->time();
    }
  }
  REQUIRE(first >= 0.0);
  CHECK(first <= 10.0);
  CHECK(last - first == Approx(40.0).margin(2.5));  // sampled each second: the first and last standing samples
}

TEST_CASE("an FCD replay of a run with incidents gives its footprints", "[traffic]") {
  const auto dir = tt::freshDir("fcd-incident");
  const std::string net = tt::straightBridgeNet(dir);
  config::TrafficConfig cfg;
  cfg.warmup_s = 10.0;
  cfg.density = config::Density::High;
  cfg.incidents = 2;
  cfg.incident_window_s = 10.0;
  cfg.fcd_output = (dir / "run.fcd.xml").string();
  std::vector<std::vector<traffic::Footprint>> live;
  core::BridgeGeometry deck;
  {
    auto src = traffic::sumo::startEmbedded(cfg, {net, 6, {}});
    deck = src->geometry();
    while (src->time() < 40.0) {
      src->advance(2.0);
      live.push_back(src->footprints());
    }
  }
  traffic::FcdReplay replay(cfg.fcd_output, deck, cfg.warmup_s);
  bool incident = false;
  for (const auto& frame : live) {
    replay.advance(2.0);
    REQUIRE(replay.footprints().size() == frame.size());
    for (size_t i = 0; i < frame.size(); ++i) {
      CHECK(replay.footprints()[i].id == frame[i].id);
      CHECK((replay.footprints()[i].box.center - frame[i].box.center).norm() < 1e-4);
      incident = incident || frame[i].id.starts_with("shm.incident");
    }
  }
  CHECK(incident);
}
