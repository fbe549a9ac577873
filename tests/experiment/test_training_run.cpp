#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "core/output_dir.hpp"
#include "experiment/training_run.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace shm;
using namespace shm::experiment;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("shm_training_run_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TrainingArgs tiny(const fs::path& dir) {
  std::ofstream(dir / "tiny.yaml") << "traffic:\n  backend: none\n  density: none\nppo:\n  buffer: 64\n  minibatch: 32\n";
  TrainingArgs a;
  a.config = (dir / "tiny.yaml").string();
  a.steps = "1000";
  a.seed = "9";
  a.set = {"ppo.epochs=3"};
  return a;
}

}  // namespace

TEST_CASE("training arguments round-trip through their stored tokens", "[experiment]") {
  const fs::path d = scratch("tokens");
  TrainingArgs a = tiny(d);
  a.eval_every = "128";
  const std::vector<std::string> t = a.tokens();
  CHECK(t == std::vector<std::string>{"--config", fs::absolute(d / "tiny.yaml").lexically_normal().string(), "--steps",
                                      "1000", "--seed", "9", "--traffic", "recorded", "--traffic-record", "3600", "--set",
                                      "ppo.epochs=3", "--eval-every", "128", "--eval-episodes", "5"});
  CHECK(TrainingArgs::fromTokens(t, "f").tokens() == t);
  CHECK_THROWS_WITH(TrainingArgs::fromTokens({"--bogus", "1"}, "f"), Catch::Contains("'--bogus'"));
  CHECK_THROWS_WITH(TrainingArgs::fromTokens({"--steps"}, "f"), Catch::Contains("--resume"));
  fs::remove_all(d);
}

TEST_CASE("a training run turns its arguments into trainer options, and a resume takes the stored ones", "[experiment]") {
  const fs::path d = scratch("run");
  const TrainingArgs a = tiny(d);
  {
    TrainingRun run(a, {(d / "out").string(), ""}, 300, 2, 0);
    CHECK(run.settings().ppo.epochs == 3);
    CHECK(run.updateSteps() == 128);     // 64 a rank, 2 ranks
    CHECK(run.roundedSteps() == 1024);
    CHECK(run.trainOptions().eval_every == 128);  // a tenth of the run, at least one update
    CHECK(run.trainOptions().checkpoint_every == 0);
    CHECK(run.trainOptions().checkpoint_every_s == 300);
    CHECK(run.trainOptions().seed == 9);
    CHECK_FALSE(run.restart());
    run.store();
    CHECK(fs::is_regular_file(d / "out" / TrainingRun::kArgsFile));
    // While it lives its folder is locked: a second run into it is refused.
    CHECK_THROWS_WITH(TrainingRun(TrainingArgs{}, {"", (d / "out").string()}, 60, 1, 0),
                      Catch::Contains("in use by another process"));
  }

  // A bare resume takes the stored arguments; with no checkpoint yet it is a restart.
  {
    TrainingRun again(TrainingArgs{}, {"", (d / "out").string()}, 60, 1, 0);
    CHECK(again.settings().ppo.epochs == 3);
    CHECK(again.restart());
    CHECK_FALSE(again.trainOptions().resume);
  }
  TrainingArgs other = a;
  other.seed = "10";
  CHECK_THROWS_WITH(TrainingRun(other, {"", (d / "out").string()}, 60, 1, 0), Catch::Contains("was trained with"));
  fs::remove_all(d);
}

TEST_CASE("a run never writes into a user's folder, and a failed one takes its own folder with it", "[experiment]") {
  const fs::path d = scratch("folder");
  const TrainingArgs a = tiny(d);
  fs::create_directories(d / "mine");
  std::ofstream(d / "mine" / "policy.shmnn") << "my policy";
  CHECK_THROWS_WITH(TrainingRun(a, {(d / "mine").string(), ""}, 300, 1, 0), Catch::Contains("no shm_train run wrote"));
  std::ifstream mine(d / "mine" / "policy.shmnn");
  CHECK(std::string(std::istreambuf_iterator<char>(mine), {}) == "my policy");

  try {
    TrainingRun run(a, {(d / "new").string(), ""}, 300, 1, 0);
    run.store();
    CHECK(fs::is_regular_file(d / "new" / shm::core::kManifest));
    throw std::runtime_error("the run fails before its first checkpoint");
  } catch (const std::runtime_error&) {
  }
  CHECK_FALSE(fs::exists(d / "new"));

  // A folder the run made and left before its first checkpoint is its own: a new run may replace it.
  { TrainingRun(a, {(d / "again").string(), ""}, 300, 1, 0).store(); }
  CHECK_NOTHROW(TrainingRun(a, {(d / "again").string(), ""}, 300, 1, 0));
  fs::remove_all(d);
}

TEST_CASE("bad training arguments name their flag", "[experiment]") {
  const fs::path d = scratch("bad");
  const auto where = [&](TrainingArgs a, RunPlace p = {}) {
    if (p.out.empty() && p.resume.empty()) p.out = (d / "out").string();
    try {
      TrainingRun(a, p, 300, 1, 0);
    } catch (const core::Error& e) {
      return e.where();
    }
    return std::string("none");
  };
  TrainingArgs a = tiny(d);
  CHECK(where(a) == "none");
  CHECK(where(a, {"", (d / "missing").string()}) == "--resume");
  CHECK(where(a, {(d / "x").string(), (d / "y").string()}) == "--out");
  TrainingArgs b = a;
  b.steps = "0";
  CHECK(where(b) == "--steps");
  b = a;
  b.record = "0";
  CHECK(where(b) == "--traffic-record");
  b = a;
  b.traffic = "live";
  CHECK(where(b) == "--traffic");
  b = a;
  b.set = {"ppo.epochs"};
  CHECK(where(b) == "--set");
  b = a;
  b.eval_episodes = "-1";
  CHECK(where(b) == "--eval-episodes");
  b = a;
  b.set = {"ppo.teacher=oracle", "ppo.bc_steps=64"};
  CHECK_THROWS_WITH(TrainingRun(b, {(d / "out").string(), ""}, 300, 1, 0),
                    Catch::Contains("ppo.teacher = 'oracle' must be empty (no teacher) or one of lawnmower, greedy, queue-aware"));
  b.set = {"ppo.teacher=queue-aware", "ppo.bc_steps=64"};
  CHECK(where(b) == "none");
  CHECK_THROWS_WITH(parseSeconds("inf", "--checkpoint-every-s", true), Catch::Contains(">= 0"));
  CHECK(parseSeconds("0", "--checkpoint-every-s", true) == 0);
  CHECK_THROWS_AS(parseSeconds("0", "--traffic-record", false), core::Error);
  fs::remove_all(d);
}

TEST_CASE("a training run lays each --bridge file over its config, once per detector", "[experiment]") {
  const fs::path d = scratch("bridges");
  TrainingArgs a = tiny(d);
  const std::string highway = SHM_SOURCE_DIR "/sumo_scenarios/highway_bridge/highway_bridge.net.xml";
  std::ofstream(d / "highway.yaml") << "net: " << highway
                                    << "\ncracks:\n  max_length_m: 6\ndetect:\n  detector: cnn\nppo:\n  epochs: 5\n";
  a.bridges = {(d / "highway.yaml").string()};
  a.detector = "canny,cnn";
  TrainingRun run(a, {(d / "out").string(), ""}, 300, 1, 0);
  REQUIRE(run.bridges().size() == 2);
  const MixBridge& main = run.bridges()[0];
  const MixBridge& more = run.bridges()[1];
  CHECK(main.net == run.net());
  CHECK(more.net == highway);
  REQUIRE(main.by_detector.size() == 2);
  REQUIRE(more.by_detector.size() == 2);
  CHECK(main.by_detector[1].detect.kind == config::DetectorKind::Cnn);
  CHECK(more.by_detector[0].detect.kind == config::DetectorKind::Canny);  // --detector over the file's
  CHECK(more.by_detector[1].detect.kind == config::DetectorKind::Cnn);
  CHECK(more.by_detector[0].cracks.max_length_m == 6);
  CHECK(main.by_detector[0].cracks.max_length_m != 6);
  CHECK(more.by_detector[0].traffic.backend == config::TrafficBackend::None);  // --config underneath
  CHECK(run.settings().detect.kind == config::DetectorKind::Canny);
  CHECK(run.settings().ppo.epochs == 3);  // the run's learner is the first bridge's; --set wins everywhere

  const std::vector<std::string> t = a.tokens();
  const auto at = std::find(t.begin(), t.end(), "--bridge");
  REQUIRE(at != t.end());
  CHECK(*(at + 1) == fs::absolute(d / "highway.yaml").lexically_normal().string());
  CHECK(TrainingArgs::fromTokens(t, "f").tokens() == t);
  fs::remove_all(d);
}

TEST_CASE("a bad --bridge file or detector list is named where it is wrong", "[experiment]") {
  const fs::path d = scratch("bad_bridges");
  const auto message = [&](const TrainingArgs& a) {
    try {
      TrainingRun(a, {(d / "out").string(), ""}, 300, 1, 0);
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string("none");
  };
  TrainingArgs a = tiny(d);
  a.bridges = {(d / "missing.yaml").string()};
  CHECK_THAT(message(a), Catch::StartsWith("--bridge: cannot read"));
  std::ofstream(d / "nonet.yaml") << "cracks:\n  max_length_m: 6\n";
  a.bridges = {(d / "nonet.yaml").string()};
  CHECK_THAT(message(a), Catch::Contains("names no net"));
  std::ofstream(d / "bad.yaml") << "net: " << SHM_SOURCE_DIR "/sumo_scenarios/bridge/bridge.net.xml"
                                << "\ncracks:\n  max_length_m: -6\n";
  a.bridges = {(d / "bad.yaml").string()};
  CHECK_THAT(message(a), Catch::Contains((d / "bad.yaml").string() + ":3: cracks.max_length_m"));
  a.bridges = {};
  a.detector = "canny,";
  CHECK_THAT(message(a), Catch::StartsWith("--detector:"));
  a.detector = "canny,,cnn";
  CHECK_THAT(message(a), Catch::StartsWith("--detector:"));
  a.detector = "canny,sobel";
  CHECK_THAT(message(a), Catch::Contains("sobel"));
  fs::remove_all(d);
}
