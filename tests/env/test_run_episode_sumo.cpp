// runEpisode with live SUMO traffic on the shipped bridge: the one env test that needs SUMO, in an
// executable of its own so the rest of the env tests link none.
#include "env/lawnmower.hpp"
#include "env/run_episode.hpp"
#include "fixture.hpp"
#include "traffic/traffic.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using namespace shm::env;

TEST_CASE("the shipped bridge under live SUMO: n - 1 moves empty and longer at high density", "[env][slow]") {
  const std::string net = std::string(SHM_SOURCE_DIR) + "/sumo_scenarios/bridge/bridge.net.xml";
  config::Settings s;  // the paper's deck, camera and rewards
  s.cracks.count = 10;
  std::vector<EpisodeMetrics> runs;
  for (config::Density d : {config::Density::None, config::Density::High}) {
    s.traffic.density = d;
    const core::BridgeGeometry deck = traffic::readDeck(s.traffic, net);
    const config::TrafficConfig tc = s.traffic;
    InspectionEnv env(s, deck,
                      [tc, net](std::uint64_t seed) { return traffic::makeTraffic(tc, {net, seed % 100000, {}}).source; },
                      test::canny());
    LawnmowerPolicy mower(env);
    runs.push_back(runEpisode(env, mower, 5).metrics);
    CHECK(env.deck().surveyableCount() == 48);
  }
  const EpisodeMetrics& none = runs[0];
  const EpisodeMetrics& high = runs[1];
  CHECK(none.completed);
  CHECK(none.moves == 47);
  CHECK(none.pauses == 0);
  CHECK(none.completion_time_s == Approx(47 * 4.0 + none.closeup_time_s));  // the moves and the close-ups
  CHECK(none.mean_vehicles_on_deck == 0.0);
  CHECK(high.completed);
  CHECK(high.coverage >= 0.98);
  CHECK(high.mean_vehicles_on_deck > 100.0);
  CHECK(high.pauses > 0);
  CHECK(high.completion_time_s > none.completion_time_s);
}
