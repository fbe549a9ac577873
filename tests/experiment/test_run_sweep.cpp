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
