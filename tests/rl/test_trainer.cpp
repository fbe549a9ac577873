#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "gridworld.hpp"
#include "rl/seeds.hpp"
#include "train_fixture.hpp"
#include "twin_group.hpp"
#include "rl/policy_file.hpp"
#include "rl/trainer.hpp"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <unistd.h>

using namespace shm;
using namespace shm::rl;
namespace fs = std::filesystem;

namespace {

using test::slurp;

fs::path freshDir(const std::string& name) { return test::freshDir("shm_rl_test", name); }

// Every CSV row without its last field (steps per second, a wall-clock figure).
std::vector<std::string> rowsWithoutTiming(const fs::path& p) {
  std::vector<std::string> out;
  std::istringstream in(slurp(p));
  for (std::string line; std::getline(in, line);) out.push_back(line.substr(0, line.rfind(',')));
  return out;
}

rl::PpoConfig smallConfig() {
  rl::PpoConfig cfg = test::smallPpoConfig();
  cfg.anneal_lr = true;
  cfg.entropy_coef = 0.01;
  cfg.value_clip = 0.2;
  return cfg;
}

TrainOptions options(const fs::path& dir, std::int64_t steps) {
  TrainOptions o;
  o.steps = steps;
  o.seed = 77;
  o.out_dir = dir.string();
  o.eval_every = 192;
  o.eval_episodes = 2;
  o.info_columns = {"steps"};
  return o;
}

}  // namespace

TEST_CASE("PPO learns the gridworld's shortest paths to >= 95 % of the optimal return", "[rl]") {
  test::Gridworld env;
  rl::PpoConfig cfg;
  cfg.hidden = {64, 64};
  cfg.buffer = 512;
  cfg.minibatch = 128;
  cfg.epochs = 4;
  cfg.learning_rate = 1e-3;
  cfg.entropy_coef = 0.01;
  TrainOptions o = options(freshDir("learn"), 40000);
  o.eval_every = 0;
  o.eval_episodes = 20;
  const TrainResult r = train(env, cfg, o);
  double optimum = 0;
  for (int i = 0; i < o.eval_episodes; ++i) optimum += env.optimalReturn(deriveSeed(o.seed, Stream::Eval, std::uint64_t(i)));
  optimum /= o.eval_episodes;
  INFO("greedy mean return " << r.last_eval.mean_reward << ", optimum " << optimum);
  CHECK(r.last_eval.mean_reward >= 0.95 * optimum);
  CHECK(r.steps == 40448);  // rounded up to whole rollouts of 512
  fs::remove_all(o.out_dir);
}

TEST_CASE("training writes the curve, evaluations, checkpoint and policy; the same seed gives the same bytes", "[rl]") {
  test::Gridworld env;
  const fs::path a = freshDir("same_a"), b = freshDir("same_b");
  int calls = 0;
  const TrainResult ra = train(env, smallConfig(), options(a, 400), [&](const UpdateLog& log) {
    ++calls;
    CHECK(log.update == calls);
    CHECK(log.total_updates == 5);
    CHECK(log.steps == 96 * calls);
    CHECK(log.steps_per_second > 0);
    return true;
  });
  train(env, smallConfig(), options(b, 400));
  CHECK(calls == 5);
  CHECK(ra.updates == 5);
  CHECK(ra.last_eval.episodes.size() == 2);
  CHECK(slurp(a / "checkpoint.shmnn") == slurp(b / "checkpoint.shmnn"));
  CHECK(slurp(a / "policy.shmnn") == slurp(b / "policy.shmnn"));
  const auto curve = rowsWithoutTiming(a / "learning_curve.csv");
  REQUIRE(curve.size() == 6);
  CHECK(curve[0] == "update,steps,mean_reward,mean_length,mean_steps,policy_loss,value_loss,entropy_loss,approx_kl,"
                    "clip_frac,explained_var,learning_rate,epochs,kickstart_coef,kickstart_loss");
  CHECK(curve == rowsWithoutTiming(b / "learning_curve.csv"));
  CHECK(slurp(a / "eval.csv") == slurp(b / "eval.csv"));
  CHECK(rowsWithoutTiming(a / "eval.csv").size() == 1 + 3);  // after 192 and 384 steps, and at the end
  const ActorCritic<float> loaded = loadPolicy(ra.policy_path, 25, 5, {16, 16});
  CHECK(loaded.numParams() > 0);
  CHECK_THROWS_WITH(loadPolicy(ra.policy_path, 25, 5, {32}), Catch::Contains("architecture mismatch"));
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST_CASE("a stopped and resumed run ends bit for bit where the uninterrupted run ends", "[rl]") {
  test::Gridworld env;
  const fs::path whole = freshDir("whole"), split = freshDir("split");
  train(env, smallConfig(), options(whole, 500));
  TrainOptions o = options(split, 500);
  o.checkpoint_every = 96;
  const TrainResult first = train(env, smallConfig(), o, [](const UpdateLog& log) { return log.update < 3; });
  CHECK(first.stopped);
  CHECK(first.updates == 3);
  // A later write of the curve that the checkpoint does not cover is dropped on resume.
  { std::ofstream(split / "learning_curve.csv", std::ios::app) << "4,384,junk\nhalf-wri"; }
  o.resume = true;
  test::Gridworld other;  // a fresh env instance: the trainer replays the unfinished episode
  const TrainResult second = train(other, smallConfig(), o);
  CHECK_FALSE(second.stopped);
  CHECK(second.updates == 6);
  CHECK(slurp(whole / "checkpoint.shmnn") == slurp(split / "checkpoint.shmnn"));
  CHECK(slurp(whole / "policy.shmnn") == slurp(split / "policy.shmnn"));
  CHECK(rowsWithoutTiming(whole / "learning_curve.csv") == rowsWithoutTiming(split / "learning_curve.csv"));
  CHECK(slurp(whole / "eval.csv") == slurp(split / "eval.csv"));
  fs::remove_all(whole);
  fs::remove_all(split);
}

namespace {

// The gridworld, raising `flag` at its `at`-th step: an interrupt that arrives during a rollout.
class InterruptingGridworld final : public Env {
public:
  InterruptingGridworld(std::atomic<bool>& flag, long at) : flag_(flag), at_(at) {}
  Observation reset(std::uint64_t seed) override { return inner_.reset(seed); }
  StepResult step(int action) override {
    if (++steps_ == at_) flag_ = true;
    return inner_.step(action);
  }
  ActionMask actionMask() const override { return inner_.actionMask(); }
  int observationSize() const override { return inner_.observationSize(); }
  int numActions() const override { return inner_.numActions(); }

private:
  test::Gridworld inner_;
  std::atomic<bool>& flag_;
  long at_, steps_ = 0;
};

// Resumes the run in `split` to its end and checks every file against the uninterrupted run in `whole`.
void resumeAndCompare(const fs::path& whole, TrainOptions o) {
  o.resume = true;
  o.interrupt = nullptr;
  test::Gridworld fresh;
  const TrainResult r = train(fresh, smallConfig(), o);
  CHECK_FALSE(r.stopped);
  const fs::path split(o.out_dir);
  CHECK(slurp(whole / "checkpoint.shmnn") == slurp(split / "checkpoint.shmnn"));
  CHECK(slurp(whole / "policy.shmnn") == slurp(split / "policy.shmnn"));
  CHECK(rowsWithoutTiming(whole / "learning_curve.csv") == rowsWithoutTiming(split / "learning_curve.csv"));
  CHECK(slurp(whole / "eval.csv") == slurp(split / "eval.csv"));
}

}  // namespace

TEST_CASE("checkpoints follow the wall clock as well as the steps, and the end", "[rl]") {
  test::Gridworld env;
  const fs::path whole = freshDir("clock_whole"), d = freshDir("clock");
  train(env, smallConfig(), options(whole, 96 * 8));
  TrainOptions o = options(d, 96 * 8);
  double now = 0;
  o.clock = [&now] { return now; };
  o.checkpoint_every_s = 250;
  // Each update takes 100 s on this clock; the callback sees the checkpoint as the last update left it.
  std::vector<std::int64_t> written;  // updates after which checkpoint.shmnn changed
  std::string last;
  const TrainResult r = train(env, smallConfig(), o, [&](const UpdateLog& log) {
    const std::string cur = slurp(d / "checkpoint.shmnn");
    if (cur != last) written.push_back(log.update - 1);
    last = cur;
    now += 100;
    return true;
  });
  CHECK(r.updates == 8);
  // At 200, 400 and 600 s: waiting for 300 s would leave 300 s of work for a kill to lose.
  CHECK(written == std::vector<std::int64_t>{2, 4, 6});
  CHECK(slurp(d / "checkpoint.shmnn") != last);           // and at the end
  CHECK(slurp(whole / "checkpoint.shmnn") == slurp(d / "checkpoint.shmnn"));

  // A run killed after the checkpoint of update 6 resumes from it to the same end.
  fs::remove_all(d);
  now = 0;
  o.steps = 96 * 8;
  std::string at6;
  train(env, smallConfig(), o, [&](const UpdateLog& log) {
    if (log.update == 7) at6 = slurp(d / "checkpoint.shmnn");
    now += 100;
    return log.update < 7;
  });
  // As if killed after update 7 before its checkpoint: the one of update 6 is what is on disk.
  { std::ofstream(d / "checkpoint.shmnn", std::ios::binary | std::ios::trunc) << at6; }
  o.checkpoint_every_s = 0;
  o.clock = {};
  resumeAndCompare(whole, o);
  fs::remove_all(whole);
  fs::remove_all(d);
}

TEST_CASE("an interrupt stops with a checkpoint after the update or the rollout it arrives in", "[rl]") {
  const fs::path whole = freshDir("int_whole"), d = freshDir("int");
  {
    test::Gridworld env;
    train(env, smallConfig(), options(whole, 500));
  }
  SECTION("during the callback of update 2: the checkpoint holds 2 updates") {
    std::atomic<bool> flag{false};
    TrainOptions o = options(d, 500);
    o.checkpoint_every_s = 0;
    o.interrupt = &flag;
    test::Gridworld env;
    const TrainResult r = train(env, smallConfig(), o, [&](const UpdateLog& log) {
      if (log.update == 2) flag = true;
      return true;
    });
    CHECK(r.stopped);
    CHECK(r.updates == 2);
    CHECK(rowsWithoutTiming(d / "learning_curve.csv").size() == 1 + 2);
    resumeAndCompare(whole, o);
  }
  SECTION("during the rollout of update 3: the checkpoint holds the 2 updates before it") {
    std::atomic<bool> flag{false};
    TrainOptions o = options(d, 500);
    o.checkpoint_every_s = 0;
    o.interrupt = &flag;
    InterruptingGridworld env(flag, 96 * 2 + 40);
    const TrainResult r = train(env, smallConfig(), o);
    CHECK(r.stopped);
    CHECK(r.updates == 2);
    CHECK(r.steps == 96 * 2);
    resumeAndCompare(whole, o);
  }
  SECTION("during the very first rollout: nothing to keep, no checkpoint") {
    std::atomic<bool> flag{false};
    TrainOptions o = options(d, 500);
    o.interrupt = &flag;
    InterruptingGridworld env(flag, 10);
    const TrainResult r = train(env, smallConfig(), o);
    CHECK(r.stopped);
    CHECK(r.updates == 0);
    CHECK(r.steps == 0);
    CHECK_FALSE(fs::exists(d / "checkpoint.shmnn"));
    CHECK(rowsWithoutTiming(d / "learning_curve.csv").size() == 1);
  }
  fs::remove_all(whole);
  fs::remove_all(d);
}

TEST_CASE("resuming from a corrupt, foreign-architecture, other-seed or missing checkpoint fails clearly", "[rl]") {
  test::Gridworld env;
  const fs::path d = freshDir("bad");
  train(env, smallConfig(), options(d, 96));
  TrainOptions o = options(d, 192);
  o.resume = true;
  rl::PpoConfig wide = smallConfig();
  wide.hidden = {32, 16};
  CHECK_THROWS_WITH(train(env, wide, o), Catch::Contains("architecture mismatch"));
  TrainOptions other_seed = o;
  other_seed.seed = 78;
  CHECK_THROWS_WITH(train(env, smallConfig(), other_seed), Catch::Contains("seed 77"));
  std::string bytes = slurp(d / "checkpoint.shmnn");
  bytes[bytes.size() / 2] ^= 0x5a;
  { std::ofstream(d / "checkpoint.shmnn", std::ios::binary | std::ios::trunc) << bytes; }
  CHECK_THROWS_WITH(train(env, smallConfig(), o), Catch::Contains("corrupt"));
  fs::remove(d / "checkpoint.shmnn");
  CHECK_THROWS_WITH(train(env, smallConfig(), o), Catch::Contains("no checkpoint"));
  TrainOptions none = options(d, 0);
  CHECK_THROWS_AS(train(env, smallConfig(), none), core::Error);
  fs::remove_all(d);
}

using test::TwinGroup;

TEST_CASE("a group counts every rank's steps, writes a checkpoint per rank and stops when ranks diverge", "[rl]") {
  test::Gridworld env;
  const fs::path d = freshDir("group");
  const TwinGroup twins(false);
  TrainOptions o = options(d, 96 * 4);
  o.group = &twins;
  const TrainResult r = train(env, smallConfig(), o);
  CHECK(r.updates == 2);  // 96 steps a rank, 2 ranks
  CHECK(r.steps == 96 * 4);
  CHECK(fs::exists(r.policy_path));
  // The checkpoint holds both ranks' collectors: one process cannot resume it.
  TrainOptions alone = options(d, 96 * 8);
  alone.resume = true;
  CHECK_THROWS_WITH(train(env, smallConfig(), alone), Catch::Contains("written by 2 rank(s), this run has 1"));
  fs::remove_all(d);

  const TwinGroup drifting(true);
  o.group = &drifting;
  CHECK_THROWS_WITH(train(env, smallConfig(), o), Catch::Contains("ranks diverged"));
  fs::remove_all(d);
}

namespace {

rl::PpoConfig kickstartConfig() {
  rl::PpoConfig cfg = smallConfig();
  cfg.teacher = "scripted";
  cfg.bc_steps = 288;
  cfg.bc_epochs = 20;
  cfg.kickstart_coef = 1.0;
  cfg.kickstart_steps = 192;
  return cfg;
}

// The kickstart columns (kickstart_coef, kickstart_loss) of each curve row, the header aside.
std::vector<std::pair<double, double>> kickstartColumns(const fs::path& curve) {
  std::vector<std::pair<double, double>> out;
  const std::vector<std::string> rows = rowsWithoutTiming(curve);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::string& r = rows[i];
    const std::size_t loss = r.rfind(','), coef = r.rfind(',', loss - 1);
    out.emplace_back(std::stod(r.substr(coef + 1, loss - coef - 1)), std::stod(r.substr(loss + 1)));
  }
  return out;
}

}  // namespace

TEST_CASE("a run with a teacher clones it first, then kickstarts PPO with a weight that decays to 0", "[rl]") {
  test::Gridworld env;
  test::GridTeacher teacher;
  const fs::path d = freshDir("kickstart");
  TrainOptions o = options(d, 96 * 4);
  CHECK_THROWS_WITH(train(env, kickstartConfig(), o), Catch::Contains("ppo.teacher = 'scripted', but no teacher"));
  o.teacher = &teacher;
  const TrainResult r = train(env, kickstartConfig(), o);
  CHECK(r.cloned);
  CHECK(r.clone.samples == 288);
  CHECK(r.clone.cross_entropy < r.clone.first_cross_entropy);
  CHECK(r.clone.agreement > 0.9);
  // Teacher surveys, then the teacher labels the rollouts of the first two updates (steps 0 and 96 of 192).
  CHECK(teacher.calls == 288 + 2 * 96);
  const auto ks = kickstartColumns(d / "learning_curve.csv");
  REQUIRE(ks.size() == 4);
  CHECK(ks[0].first == 1.0);
  CHECK(ks[1].first == 0.5);
  CHECK(ks[2].first == 0);
  CHECK(ks[3].first == 0);
  CHECK(ks[0].second > 0);
  CHECK(ks[2].second == 0);
  // The cloned start flies the teacher's shortest paths from the first evaluation on.
  const std::vector<std::string> evals = rowsWithoutTiming(d / "eval.csv");
  REQUIRE(evals.size() >= 2);
  double optimum = 0;
  for (int i = 0; i < o.eval_episodes; ++i) optimum += env.optimalReturn(deriveSeed(o.seed, Stream::Eval, std::uint64_t(i)));
  optimum /= o.eval_episodes;
  INFO("greedy mean return " << r.last_eval.mean_reward << ", optimum " << optimum);
  CHECK(r.last_eval.mean_reward >= 0.95 * optimum);
  fs::remove_all(d);
}

TEST_CASE("a kickstarted run stopped and resumed ends bit for bit where the uninterrupted run ends", "[rl]") {
  test::Gridworld env;
  test::GridTeacher teacher;
  const fs::path whole = freshDir("ks_whole"), split = freshDir("ks_split");
  TrainOptions w = options(whole, 96 * 5);
  w.teacher = &teacher;
  train(env, kickstartConfig(), w);
  TrainOptions o = options(split, 96 * 5);
  o.teacher = &teacher;
  o.checkpoint_every = 96;
  const TrainResult first = train(env, kickstartConfig(), o, [](const UpdateLog& log) { return log.update < 1; });
  CHECK(first.cloned);
  REQUIRE(first.updates == 1);  // stopped inside the decay
  o.resume = true;
  test::Gridworld other;
  const int calls = teacher.calls;
  const TrainResult second = train(other, kickstartConfig(), o);
  CHECK_FALSE(second.cloned);  // the checkpoint holds the cloned networks
  CHECK(teacher.calls - calls == 96);  // only the second update's rollout is still kickstarted
  CHECK(slurp(whole / "checkpoint.shmnn") == slurp(split / "checkpoint.shmnn"));
  CHECK(slurp(whole / "policy.shmnn") == slurp(split / "policy.shmnn"));
  CHECK(rowsWithoutTiming(whole / "learning_curve.csv") == rowsWithoutTiming(split / "learning_curve.csv"));
  fs::remove_all(whole);
  fs::remove_all(split);
}

TEST_CASE("in a group every rank clones its share of the teacher's steps with the summed gradient", "[rl]") {
  test::Gridworld env;
  test::GridTeacher teacher;
  const fs::path d = freshDir("ks_group");
  const TwinGroup twins(false);
  TrainOptions o = options(d, 96 * 2);
  o.group = &twins;
  o.teacher = &teacher;
  const TrainResult r = train(env, kickstartConfig(), o);
  CHECK(r.cloned);
  CHECK(r.clone.samples == 144);  // 288 over 2 ranks
  CHECK(r.clone.agreement > 0.8);
  CHECK(r.updates == 1);
  fs::remove_all(d);
}
