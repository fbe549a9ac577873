// Run under `mpiexec -np N` by CTest: data-parallel PPO on the test gridworld. Checks that every rank
// ends with rank 0's parameters, that a stopped and resumed N-rank run ends where the uninterrupted
// one does, and against plain single-process training with the same seed: equal bit for bit at
// N = 1, different at N > 1 (the other ranks' rollouts count). Exit 0 when all hold.

#include "../rl/gridworld.hpp"
#include "../rl/train_fixture.hpp"
#include "dist/communicator.hpp"
#include "dist/training_group.hpp"
#include "rl/trainer.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

using namespace shm;
namespace fs = std::filesystem;

namespace {

rl::PpoConfig smallConfig() {
  rl::PpoConfig cfg = rl::test::smallPpoConfig();
  cfg.anneal_lr = true;
  cfg.entropy_coef = 0.01;
  cfg.target_kl = 0.05;  // the early stop must be taken on every rank alike
  return cfg;
}

rl::TrainOptions options(const fs::path& dir, const rl::Collective* group) {
  rl::TrainOptions o;
  o.steps = 96 * 24;  // 12 updates on 2 ranks: the periodic and the final sync check both run
  o.seed = 11;
  o.out_dir = dir.string();
  o.eval_episodes = 2;
  o.eval_every = 96 * 8;
  o.checkpoint_every = 96 * 4;
  o.info_columns = {"steps"};
  o.group = group;
  return o;
}

std::string bytes(const nn::Vec<float>& v) {
  return {reinterpret_cast<const char*>(v.data()), sizeof(float) * std::size_t(v.size())};
}

using rl::test::slurp;

// learning_curve.csv without its last column (steps per second, a wall-clock figure).
std::string curveWithoutTiming(const fs::path& p) {
  std::ifstream in(p);
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

int failed(const std::string& what) {
  std::fprintf(stderr, "mpi_train_sync: %s\n", what.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  dist::Communicator comm(argc, argv);
  if (argc != 2) return failed("usage: mpi_train_sync SCRATCH_DIR");
  const dist::TrainingGroup group(comm);
  const bool root = comm.rank() == 0;
  const fs::path dir(argv[1]);
  if (root) fs::remove_all(dir);
  comm.barrier();

  try {
    rl::test::Gridworld env;
    const rl::TrainResult whole = rl::train(env, smallConfig(), options(dir / "whole", &group));
    const std::vector<std::string> all = comm.gather(bytes(whole.final_params));

    rl::test::Gridworld env2;
    rl::train(env2, smallConfig(), options(dir / "resumed", &group),
              [](const rl::UpdateLog& log) { return log.update < 3; });
    comm.barrier();  // rank 0 may still be writing the checkpoint the others resume from
    rl::TrainOptions again = options(dir / "resumed", &group);
    again.resume = true;
    rl::test::Gridworld env3;
    const rl::TrainResult resumed = rl::train(env3, smallConfig(), again);
    const std::vector<std::string> allResumed = comm.gather(bytes(resumed.final_params));
    if (!root) return 0;

    for (int r = 1; r < comm.size(); ++r)
      if (all[std::size_t(r)] != all[0]) return failed("rank " + std::to_string(r) + " ended with other parameters");
    for (int r = 0; r < comm.size(); ++r)
      if (allResumed[std::size_t(r)] != all[0])
        return failed("rank " + std::to_string(r) + ": the stopped and resumed run ended elsewhere");
    if (curveWithoutTiming(dir / "resumed" / "learning_curve.csv") != curveWithoutTiming(dir / "whole" / "learning_curve.csv"))
      return failed("the resumed run's learning curve differs from the uninterrupted one");

    rl::test::Gridworld alone;
    const rl::TrainResult plain = rl::train(alone, smallConfig(), options(dir / "plain", nullptr));
    const bool same = bytes(plain.final_params) == all[0] &&
                      slurp(dir / "plain" / "policy.shmnn") == slurp(dir / "whole" / "policy.shmnn") &&
                      curveWithoutTiming(dir / "plain" / "learning_curve.csv") ==
                          curveWithoutTiming(dir / "whole" / "learning_curve.csv");
    if (comm.size() == 1 && !same) return failed("one rank differs from plain training");
    if (comm.size() > 1 && same) return failed(std::to_string(comm.size()) + " ranks trained exactly as one (no data-parallelism)");
    if (whole.steps != plain.steps) return failed("step counts differ: " + std::to_string(whole.steps) + " vs " + std::to_string(plain.steps));
    std::printf("mpi_train_sync: %d rank(s) in sync over %lld updates, %lld steps\n", comm.size(),
                (long long)whole.updates, (long long)whole.steps);
    fs::remove_all(dir);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mpi_train_sync: rank %d: %s\n", comm.rank(), e.what());
    comm.abort(1);
  }
}
