#include "traffic/traffic.hpp"

#include "core/error.hpp"
#include "traffic/occupancy.hpp"
#include "test_nets.hpp"

#include <catch2/catch.hpp>

using namespace shm;
namespace tt = shm::traffic::test;

TEST_CASE("makeTraffic builds each backend with the deck of the net", "[traffic]") {
  const auto dir = tt::freshDir("factory");
  const std::string net = tt::straightBridgeNet(dir);
  config::TrafficConfig cfg;
  cfg.warmup_s = 20.0;
  cfg.backend = config::TrafficBackend::None;
  auto none = traffic::makeTraffic(cfg, {net, 1, {}});
  CHECK(none.geometry.length == Approx(402.0).margin(1.0));
  none.source->advance(10.0);
  CHECK(none.source->time() == Approx(10.0));
  CHECK(none.source->footprints().empty());

  cfg.backend = config::TrafficBackend::Libsumo;
  cfg.fcd_output = (dir / "f.xml").string();
  {
    auto live = traffic::makeTraffic(cfg, {net, 1, {}});
    live.source->advance(20.0);
    CHECK_FALSE(live.source->footprints().empty());
  }
  cfg.backend = config::TrafficBackend::Fcd;
  cfg.fcd_input = cfg.fcd_output;
  cfg.fcd_output.clear();
  auto replay = traffic::makeTraffic(cfg, {net, 1, {}});
  replay.source->advance(20.0);
  CHECK_FALSE(replay.source->footprints().empty());

  cfg.fcd_input.clear();
  CHECK_THROWS_AS(traffic::makeTraffic(cfg, {net, 1, {}}), core::Error);
}
