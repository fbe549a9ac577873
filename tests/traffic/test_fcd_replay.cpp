#include "traffic/fcd_replay.hpp"

#include "core/error.hpp"
#include "traffic/bridge_geometry.hpp"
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

TEST_CASE("FCD errors name file and line; timesteps must increase", "[traffic]") {
  const auto dir = tt::freshDir("fcdbad");
  const auto deck = traffic::bridgeGeometry({core::LaneShape{"e_0", "e", {{0, 0}, {100, 0}}, 3.2}}, 0.0);
  tt::writeFile(dir / "t.rou.xml", "<routes><vType id='car' length='4' width='2'/></routes>");
  const std::vector<std::string> types{(dir / "t.rou.xml").string()};
  const std::string f = (dir / "f.xml").string();
  tt::writeFile(f, "<fcd-export>\n<timestep time='1.0'>\n<vehicle id='v' x='5o' y='0' angle='90' type='car'/>\n</timestep>\n</fcd-export>");
  CHECK_THROWS_WITH(traffic::FcdReplay(f, deck, 0.0, types), "fcd: " + f + ":3: x '5o' is not a number");
  tt::writeFile(f, "<fcd-export>\n<timestep time='1.0'/>\n<timestep time='2.0'/>\n<timestep time='1.5'/>\n</fcd-export>");
  CHECK_THROWS_WITH(traffic::FcdReplay(f, deck, 0.0, types),
                    "fcd: " + f + ":4: timestep 1.5 s does not follow 2.000000 s (timesteps must increase)");
}

TEST_CASE("a plain FCD file of SUMO's default type replays with no sidecar; a named type file must exist", "[traffic]") {
  const auto dir = tt::freshDir("fcdplain");
  const auto deck = traffic::bridgeGeometry({core::LaneShape{"e_0", "e", {{0, 0}, {100, 0}}, 3.2}}, 0.0);
  const std::string f = (dir / "plain.xml").string();
  tt::writeFile(f, "<fcd-export><timestep time='0.0'><vehicle id='v' x='50' y='0' angle='90' type='DEFAULT_VEHTYPE'/>"
                   "</timestep><timestep time='1.0'/></fcd-export>");
  traffic::FcdReplay replay(f, deck, 1.0);
  REQUIRE(replay.footprints().size() == 1);
  CHECK(replay.footprints()[0].box.length == 5.0);
  CHECK_THROWS_AS(traffic::FcdReplay(f, deck, 1.0, {(dir / "missing.rou.xml").string()}), core::Error);
}
