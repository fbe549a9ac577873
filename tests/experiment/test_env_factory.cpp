#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "experiment/env_factory.hpp"
#include "experiment/settings.hpp"

#include <set>

using namespace shm;
using namespace shm::experiment;

namespace {

const std::string kBridge = SHM_SOURCE_DIR "/sumo_scenarios/bridge/bridge.net.xml";
const std::string kHighway = SHM_SOURCE_DIR "/sumo_scenarios/highway_bridge/highway_bridge.net.xml";

// No SUMO: the deck comes from the net, the traffic is none.
config::Settings quiet(const std::string& file = "") {
  return loadSettings(file, {{"traffic.backend", "none", "test"}, {"traffic.density", "none", "test"}});
}

}  // namespace

TEST_CASE("an env mix has an env per bridge and detector, and each seed plays one of them", "[experiment]") {
  config::Settings cnn = quiet();
  cnn.detect.kind = config::DetectorKind::Cnn;
  cnn.detect.cnn.model = SHM_SOURCE_DIR "/models/crack_cnn.shmnn";
  const std::vector<MixBridge> bridges = {{kBridge, {quiet(), cnn}},
                                          {kHighway, {quiet(SHM_SOURCE_DIR "/configs/highway_bridge.yaml")}}};
  EnvOptions opts;
  opts.traffic = TrafficMode::Recorded;
  opts.record_s = 20;
  MixBundle mix = makeEnvMix(bridges, opts);
  REQUIRE(mix.members.size() == 3);
  CHECK(mix.members[0].env->deck().grid.cols == 8);
  CHECK(mix.members[1].env->deck().grid.cols == 8);
  CHECK(mix.members[2].env->deck().grid.cols > 60);  // 11 m cells along 800 m
  CHECK(mix.members[0].env->detector().name() == "canny");
  CHECK(mix.members[1].env->detector().name() == "cnn");
  CHECK(mix.members[0].recording == mix.members[1].recording);  // one bridge's traffic, fed once
  CHECK(mix.members[0].recording != mix.members[2].recording);

  std::set<std::size_t> played;
  for (std::uint64_t seed = 1; played.size() < 3 && seed <= 200; ++seed) {
    const rl::Observation o = mix.env->reset(seed);
    const std::size_t m = mix.env->current();
    played.insert(m);
    CHECK(o == mix.members[m].env->reset(seed));  // the member's own episode, untouched by the mix
  }
  CHECK(played.size() == 3);

  // Episodes inverse to the cells: every member gets about the same share of the cells flown.
  double cellsFlown[3] = {0, 0, 0};
  for (std::uint64_t seed = 1; seed <= 4000; ++seed) {
    const std::size_t m = mix.env->memberOf(seed);
    cellsFlown[m] += mix.members[m].env->deck().surveyableCount();
  }
  CHECK(cellsFlown[1] / cellsFlown[0] == Approx(1.0).margin(0.15));
  CHECK(cellsFlown[2] / cellsFlown[0] == Approx(1.0).margin(0.15));
}

TEST_CASE("an env mix refuses what its bridges cannot share", "[experiment]") {
  config::Settings wide = quiet();
  wide.env.obs_window = 7;
  EnvOptions opts;
  opts.traffic = TrafficMode::Recorded;
  opts.record_s = 5;
  CHECK_THROWS_WITH(makeEnvMix({{kBridge, {quiet()}}, {kHighway, {wide}}}, opts),
                    Catch::Contains("env.obs_window and env.obs_coarse must agree"));
  opts.traffic = TrafficMode::Continuing;
  CHECK_THROWS_WITH(makeEnvMix({{kBridge, {quiet()}}, {kHighway, {quiet()}}}, opts),
                    Catch::Contains("libsumo runs one per process"));
  CHECK_THROWS_WITH(makeEnvMix({{kBridge, {}}}, opts), Catch::Contains("no detector"));
}
