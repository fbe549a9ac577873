#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "experiment/settings.hpp"

#include <string>

using namespace shm;
using Catch::Matchers::Contains;

namespace {
std::string errorOf(const std::string& yaml, const std::vector<config::Override>& o = {}) {
  try {
    experiment::parseSettings(yaml, "test.yaml", o);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("the shipped default config equals the built-in defaults", "[experiment]") {
  const experiment::Settings file = experiment::loadSettings(std::string(SHM_SOURCE_DIR) + "/configs/default.yaml");
  const experiment::Settings builtin;
  CHECK(file.uav.altitude_m == builtin.uav.altitude_m);
  CHECK(file.uav.scan_range_m == 100.0);
  CHECK(file.env.pause_limit == 200);
  CHECK(file.env.reward.end == 20.0);
  CHECK(file.ppo.hidden == std::vector<int>{256, 256});
  CHECK(file.ppo.learning_rate == 1e-4);
  CHECK(file.ppo.buffer == builtin.ppo.buffer);
  CHECK(file.ppo.teacher.empty());
  CHECK(file.ppo.bc_steps == builtin.ppo.bc_steps);
  CHECK(file.ppo.bc_epochs == builtin.ppo.bc_epochs);
  CHECK(file.ppo.kickstart_coef == builtin.ppo.kickstart_coef);
  CHECK(file.ppo.kickstart_steps == builtin.ppo.kickstart_steps);
  CHECK(file.traffic.flow_per_lane_vph == builtin.traffic.flow_per_lane_vph);
  CHECK(file.traffic.density == config::Density::High);
  CHECK(file.detect.canny.score_threshold == 0.6);
  CHECK(file.limits.max_raster_mb == builtin.limits.max_raster_mb);
  CHECK(file.limits.max_grid_cells == builtin.limits.max_grid_cells);
  CHECK(file.limits.max_image_mb == builtin.limits.max_image_mb);
  CHECK(file.twin_growth.width_rate_per_year == builtin.twin_growth.width_rate_per_year);
  CHECK(file.twin_growth.length_rate_per_year == builtin.twin_growth.length_rate_per_year);
  CHECK(file.twin_growth.rate_spread == builtin.twin_growth.rate_spread);
  CHECK(file.twin_growth.new_cracks_per_year == builtin.twin_growth.new_cracks_per_year);
  CHECK(file.twin_tracker.gate_m == builtin.twin_tracker.gate_m);
  CHECK(file.twin_tracker.max_angle_deg == builtin.twin_tracker.max_angle_deg);
  CHECK(file.twin_tracker.short_m == builtin.twin_tracker.short_m);
  CHECK(file.twin_tracker.growing_rate_per_year == builtin.twin_tracker.growing_rate_per_year);
  CHECK(file.twin_tracker.growing_step == builtin.twin_tracker.growing_step);
  CHECK(file.twin_tracker.partial_share == builtin.twin_tracker.partial_share);
  CHECK(file.twin_tracker.resolvable_width_m == builtin.twin_tracker.resolvable_width_m);
}

TEST_CASE("the twin section is read by twin's rules, named by file line or flag", "[experiment]") {
  const experiment::Settings s = experiment::parseSettings("twin:\n  width_rate_per_year: 0.8\n  gate_m: 4\n");
  CHECK(s.twin_growth.width_rate_per_year == 0.8);
  CHECK(s.twin_tracker.gate_m == 4.0);
  CHECK(s.twin_growth.new_cracks_per_year == 2.0);
  CHECK_THAT(errorOf("twin:\n  max_angle_deg: 120\n"), Contains("test.yaml:2: twin.max_angle_deg = 120 is out of range [0, 90]"));
  CHECK_THAT(errorOf("", {{"twin.width_rate_per_year", "-1", "--width-rate"}}), Contains("--width-rate: twin.width_rate_per_year"));
}

TEST_CASE("every key of the shipped configs is known", "[experiment]") {
  for (const char* f : {"default.yaml", "highway_bridge.yaml", "ppo_train.yaml", "ppo_kickstart.yaml"})
    CHECK_NOTHROW(experiment::loadSettings(std::string(SHM_SOURCE_DIR) + "/configs/" + f));
}

TEST_CASE("the ppo section is read over its defaults by rl's rules, named by file line or flag", "[experiment]") {
  const experiment::Settings s = experiment::parseSettings("seed: 42\nppo:\n  hidden: [64]\n  epochs: 3\n");
  CHECK(s.seed == 42);
  CHECK(s.ppo.hidden == std::vector<int>{64});
  CHECK(s.ppo.epochs == 3);
  CHECK(s.ppo.buffer == 3072);
  CHECK_THAT(errorOf("ppo:\n  clip: 1.5\n"), Contains("test.yaml:2: ppo.clip = 1.5 is out of range (0, 1)"));
  CHECK_THAT(errorOf("ppo:\n  minibatch: 4000\n"), Contains("ppo.minibatch = 4000 must not exceed ppo.buffer"));
  CHECK_THAT(errorOf("", {{"ppo.epochs", "0", "--epochs"}}), Contains("--epochs: ppo.epochs = 0 is out of range [1, 10000]"));
  CHECK_THAT(errorOf("ppo:\n  epoch: 3\n"), Contains("did you mean 'ppo.epochs'"));
  const experiment::Settings t = experiment::parseSettings("ppo:\n  teacher: queue-aware\n  bc_steps: 3072\n");
  CHECK(t.ppo.teacher == "queue-aware");
  CHECK(t.ppo.bc_steps == 3072);
  CHECK_THAT(errorOf("ppo:\n  teacher: greedy\n  kickstart_coef: 0.5\n"),
             Contains("ppo.kickstart_steps = 0 with ppo.kickstart_coef > 0"));
}
