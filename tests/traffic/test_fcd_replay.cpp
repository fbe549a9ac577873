#include "traffic/fcd_replay.hpp"

#include "core/error.hpp"
#include "traffic/bridge_geometry.hpp"
#include "traffic/sumo/sumo_source.hpp"
#include "test_nets.hpp"

#include <catch2/catch.hpp>

using namespace shm;
namespace tt = shm::traffic::test;

TEST_CASE("FCD replay reads timesteps, sizes from vTypes, and keeps vehicles on the deck", "[traffic]") {
  const auto dir = tt::freshDir("fcd");
  const auto deck = traffic::bridgeGeometry({core::LaneShape{"e_0", "e", {{0, 0}, {100, 0}}, 3.2}}, 0.0);
  tt::writeFile(dir / "t.rou.xml", "<routes><vType id='bus' vClass='bus'/><vType id='car' length='4' width='2'/></routes>");
  tt::writeFile(dir / "f.xml",
                "<fcd-export><timestep time='8.00'/><timestep time='9.00'>"
                "<vehicle id='v1' x='50' y='0' angle='90' type='car' speed='10'/>"
                "<vehicle id='v2' x='500' y='0' angle='90' type='car' speed='10'/></timestep>"
                "<timestep time='10.00'><vehicle id='v1' x='60' y='0' angle='90' type='bus' speed='10'/></timestep>"
                "</fcd-export>");
  traffic::FcdReplay replay((dir / "f.xml").string(), deck, 10.0, {(dir / "t.rou.xml").string()});
  CHECK(replay.stepLength() == 1.0);
  CHECK(replay.time() == 0.0);
  REQUIRE(replay.footprints().size() == 1);  // v2 is off the deck
  CHECK(replay.footprints()[0].box.center.x() == Approx(48.0));  // 4 m car behind its front at x = 50
  replay.advance(1.0);
  REQUIRE(replay.footprints().size() == 1);
  CHECK(replay.footprints()[0].box.length == 12.0);  // bus: SUMO class default
  CHECK_THROWS_AS(replay.advance(1.0), core::Error);  // past the end
  CHECK_THROWS_AS(traffic::FcdReplay((dir / "f.xml").string(), deck, 20.0, {(dir / "t.rou.xml").string()}), core::Error);
  CHECK_THROWS_AS(traffic::FcdReplay((dir / "f.xml").string(), deck, 10.0), core::Error);  // no sidecar: no sizes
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
