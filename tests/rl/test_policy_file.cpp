#include <catch2/catch.hpp>

#include "core/rng.hpp"
#include "rl/policy_file.hpp"
#include "train_fixture.hpp"

#include <filesystem>

using namespace shm;
using namespace shm::rl;
namespace fs = std::filesystem;

TEST_CASE("a saved policy loads back into the same networks and refuses another architecture", "[rl]") {
  const fs::path d = test::freshDir("shm_rl_test", "policy_file");
  fs::create_directories(d);
  core::Rng rng(5);
  const ActorCritic<float> model(25, 5, {16, 16}, rng);
  const std::string path = (d / "policy.shmnn").string();
  savePolicy(path, model);
  const ActorCritic<float> loaded = loadPolicy(path, 25, 5, {16, 16});
  CHECK(loaded.flatParams() == model.flatParams());
  CHECK_THROWS_WITH(loadPolicy(path, 25, 5, {32}), Catch::Contains("architecture mismatch"));
  CHECK_THROWS_WITH(loadPolicy((d / "missing.shmnn").string(), 25, 5, {16, 16}), Catch::Contains("cannot read"));
  fs::remove_all(d);
}
