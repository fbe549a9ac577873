#include "traffic/sumo/sumo_source.hpp"

#include "../test_nets.hpp"

#include <catch2/catch.hpp>

using namespace shm;
namespace tt = shm::traffic::test;

namespace {
// Footprints at every second of a 60 s run after a 30 s warm-up.
std::vector<std::vector<traffic::Footprint>> record(traffic::TrafficSource& src) {
  std::vector<std::vector<traffic::Footprint>> out;
  while (src.time() < 60.0) {
    src.advance(1.0);
    out.push_back(src.footprints());
  }
  return out;
}
}  // namespace

TEST_CASE("TraCI gives the same footprints as embedded SUMO for the same seed", "[traffic]") {
  const auto dir = tt::freshDir("traci");
  const std::string net = tt::straightBridgeNet(dir);
  config::TrafficConfig cfg;
  cfg.warmup_s = 30.0;
  cfg.density = config::Density::Medium;
  std::vector<std::vector<traffic::Footprint>> embedded, traci;
  {
    auto src = traffic::sumo::startEmbedded(cfg, {net, 11, {}});
    embedded = record(*src);
  }
  {
    auto src = traffic::sumo::startTraci(cfg, {net, 11, {}});
    traci = record(*src);
  }
  REQUIRE(embedded.size() == traci.size());
  size_t vehicles = 0;
  for (size_t t = 0; t < embedded.size(); ++t) {
    REQUIRE(embedded[t].size() == traci[t].size());
    for (size_t i = 0; i < embedded[t].size(); ++i) {
      const auto &a = embedded[t][i], &b = traci[t][i];
      CHECK(a.id == b.id);
      CHECK(a.type == b.type);
      CHECK(a.box.center.x() == b.box.center.x());
      CHECK(a.box.center.y() == b.box.center.y());
      CHECK(a.box.heading == b.box.heading);
      CHECK(a.box.length == b.box.length);
      ++vehicles;
    }
  }
  CHECK(vehicles > 100);
}
