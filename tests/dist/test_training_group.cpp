// The rl::Collective view of the communicator: forwarding, and that a one-rank group trains exactly
// as the plain trainer does.

#include <catch2/catch.hpp>

#include "../rl/gridworld.hpp"
#include "../rl/train_fixture.hpp"
#include "dist/communicator.hpp"
#include "tool_args.hpp"
#include "dist/training_group.hpp"
#include "rl/trainer.hpp"

#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

using namespace shm;
namespace fs = std::filesystem;

namespace {

using dist::test::Args;

using rl::test::slurp;

fs::path freshDir(const std::string& name) { return rl::test::freshDir("shm_dist_test", name); }

rl::PpoConfig smallConfig() {
  rl::PpoConfig cfg = rl::test::smallPpoConfig();
  cfg.target_kl = 0.05;
  return cfg;
}

}  // namespace

TEST_CASE("the training group forwards to the communicator", "[dist]") {
  Args a;
  dist::Communicator comm(a.argc, a.ptr);
  const dist::TrainingGroup group(comm);
  const rl::Collective& c = group;
  CHECK(c.rank() == comm.rank());
  CHECK(c.size() == comm.size());
  std::vector<float> f{2.0f, 4.0f};
  c.allreduceSum(f);
  c.broadcast(f);
  CHECK(f == std::vector<float>{2.0f, 4.0f});
  std::vector<double> d{0.5};
  c.allreduceSum(d);
  CHECK(d[0] == 0.5);
  CHECK(c.gather("state") == std::vector<std::string>{"state"});
}

TEST_CASE("training with a one-rank group gives the plain trainer's bytes", "[dist]") {
  Args a;
  dist::Communicator comm(a.argc, a.ptr);
  const dist::TrainingGroup group(comm);
  const fs::path plain = freshDir("plain"), grouped = freshDir("grouped");
  rl::TrainOptions o;
  o.steps = 400;
  o.seed = 5;
  o.eval_episodes = 1;
  o.out_dir = plain.string();
  rl::test::Gridworld env;
  const rl::TrainResult p = rl::train(env, smallConfig(), o);
  o.out_dir = grouped.string();
  o.group = &group;
  rl::test::Gridworld env2;
  const rl::TrainResult g = rl::train(env2, smallConfig(), o);
  CHECK(g.steps == p.steps);
  CHECK(g.updates == p.updates);
  CHECK(g.final_params == p.final_params);
  CHECK(slurp(grouped / "policy.shmnn") == slurp(plain / "policy.shmnn"));
  CHECK(slurp(grouped / "checkpoint.shmnn") == slurp(plain / "checkpoint.shmnn"));
  fs::remove_all(plain);
  fs::remove_all(grouped);
}
