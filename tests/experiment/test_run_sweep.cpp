#include <catch2/catch.hpp>

#include "experiment/run_sweep.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

using namespace shm;
namespace fs = std::filesystem;

namespace {

experiment::SweepPlan emptyRoadPlan() {
  experiment::SweepPlan plan;
  for (int falseCracks : {0, 1}) {
    experiment::Settings s;
    s.traffic.backend = config::TrafficBackend::None;
    s.traffic.density = config::Density::None;
    s.cracks.count = 1;
    s.cracks.false_count = falseCracks;
    plan.settings.push_back(s);
  }
  plan.policies = {experiment::PolicyKind::Lawnmower};
  plan.net = std::string(SHM_SOURCE_DIR) + "/sumo_scenarios/bridge/bridge.net.xml";
  plan.progress = false;
  return plan;
}

const dist::Communicator& singleProcess() {
  static int argc = 1;
  static char name[] = "test";
  static char* args[] = {name, nullptr};
  static char** argv = args;
  static dist::Communicator comm(argc, argv);
  return comm;
}

}  // namespace

TEST_CASE("a sweep writes one run and one crack map per cell, in sweep order", "[experiment]") {
  const fs::path out = fs::temp_directory_path() / ("shm_test_sweep_" + std::to_string(getpid()));
  fs::remove_all(out);
  experiment::runSweep(emptyRoadPlan(), singleProcess(), out);
  std::ifstream f(out / "summary.json");
  const auto runs = nlohmann::json::parse(f).at("runs");
  REQUIRE(runs.size() == 2);
  CHECK(runs[0]["false_cracks"] == 0);
  CHECK(runs[1]["false_cracks"] == 1);
  CHECK(fs::exists(out / "episodes.csv"));
  CHECK(fs::exists(out / "density-none_cracks-1_false-1_canny_lawnmower" / "crack_map" / "detections.geojson"));
  fs::remove_all(out);
}

TEST_CASE("a failing cell fails the sweep and leaves no --out", "[experiment]") {
  const fs::path out = fs::temp_directory_path() / ("shm_test_sweep_fail_" + std::to_string(getpid()));
  fs::remove_all(out);
  experiment::SweepPlan plan = emptyRoadPlan();
  plan.policies = {experiment::PolicyKind::Ppo};
  plan.model = "/nonexistent/policy.shmnn";
  CHECK_THROWS_AS(experiment::runSweep(plan, singleProcess(), out), std::runtime_error);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("paired figures: each cell of a setting against the reference, the oracle and the lower bound", "[experiment]") {
  using experiment::PolicyKind;
  const auto cell = [](std::vector<double> times, std::vector<double> bounds) {
    return nlohmann::json{{"summary", nlohmann::json::object()}, {"times", times}, {"bounds", bounds}};
  };
  nlohmann::json mower = cell({100, 200, 300}, {50, 50, 50}), ppo = cell({80, 220, 240}, {50, 50, 50}),
                 oracle = cell({50, 100, 100}, {50, 50, 50});
  std::vector<nlohmann::json*> setting = {&mower, &ppo, &oracle};
  experiment::addPairedFigures(setting, {PolicyKind::Lawnmower, PolicyKind::Ppo, PolicyKind::Oracle}, PolicyKind::Lawnmower);
  const nlohmann::json& p = ppo["summary"];
  CHECK(p["paired"]["reference"] == "lawnmower");
  CHECK(p["paired"]["mean_ratio"].get<double>() == Approx((0.8 + 1.1 + 0.8) / 3));
  CHECK(p["paired"]["share_faster"].get<double>() == Approx(2.0 / 3));
  CHECK(p["over_oracle"]["mean_ratio"].get<double>() == Approx((1.6 + 2.2 + 2.4) / 3));
  CHECK(oracle["summary"]["over_bound"]["mean_ratio"].get<double>() == Approx((1.0 + 2.0 + 2.0) / 3));
  CHECK(mower["summary"]["paired"]["mean_ratio"].get<double>() == Approx(1.0));
  // Without the reference among the policies, no paired object; a zero bound gives no over_bound.
  nlohmann::json greedy = cell({100}, {0});
  std::vector<nlohmann::json*> alone = {&greedy};
  experiment::addPairedFigures(alone, {PolicyKind::Greedy}, PolicyKind::Lawnmower);
  CHECK_FALSE(greedy["summary"].contains("paired"));
  CHECK_FALSE(greedy["summary"].contains("over_oracle"));
  CHECK_FALSE(greedy["summary"].contains("over_bound"));
}
