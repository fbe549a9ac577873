// rl benchmarks, single core. rl_ppo_update: one PPO update with Table II's sizes (buffer 3072,
// minibatch 768, 2 x 256 ReLU actor and critic) on ~100-value observations and 5 actions, as GFLOP/s
// of the networks' forward + backward products next to Eigen's float GEMM rate measured in the same
// run (issue 6's target: >= 50 %). The time covers the whole update (minibatch gathering, masked
// softmax, loss, gradient clipping, Adam), so the figure is what training gets, not a kernel peak.
// rl_train_gridworld: end-to-end training steps per second (rollout + update) on the tests'
// gridworld, whose own step cost is negligible, i.e. the learner's ceiling on steps/s.
// Times are the best of a few repetitions: on a shared machine the minimum reflects the code.

#include "bench.hpp"

#include "../../tests/rl/gridworld.hpp"  // the tests' 5 x 5 gridworld, reused as a near-free env
#include "rl/collector.hpp"
#include "rl/ppo.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <string>

namespace {

using namespace shm;
using bench::bestOf;
using bench::gemmGflops;
using Clock = std::chrono::steady_clock;

// FLOPs of forward + backward of one MLP for one sample: one product per layer forward, two backward
// (weights and inputs) except the first layer's input gradient, which the network skips.
double mlpFlopsPerSample(int in, const std::vector<int>& hidden, int out) {
  double macs = 0, first = 0;
  int prev = in;
  for (int h : hidden) {
    macs += double(prev) * h;
    if (first == 0) first = double(prev) * h;
    prev = h;
  }
  macs += double(prev) * out;
  return 2.0 * (3 * macs - first);
}

bench::Register update("rl_ppo_update", [](bench::Report& rep) {
  const double g = gemmGflops();
  const int obs = 100, actions = 5;
  rl::PpoConfig cfg;  // Table II: buffer 3072, minibatch 768, hidden 2 x 256
  cfg.epochs = 2;         // the rate per epoch is what matters; 20 epochs only multiply the time
  rl::Ppo ppo(obs, actions, cfg, 1);
  rl::RolloutBuffer buf(cfg.buffer, obs, actions);
  core::Rng rng(2);
  for (int i = 0; i < cfg.buffer; ++i) {
    rl::Observation o(obs);
    for (int k = 0; k < obs; ++k) o[k] = float(rng.uniform(-1, 1));
    rl::ActionMask mask(actions, true);
    mask[std::size_t(rng.index(actions))] = i % 3 != 0;  // some masked actions, as at the deck's edges
    int a;
    do a = int(rng.index(actions));
    while (!mask[std::size_t(a)]);
    const rl::ActStep s = ppo.model().act(o, mask, rng, false);
    buf.add(o, mask, a, s.log_prob, s.value, float(rng.uniform(-1, 1)), i % 200 == 199, 0.0f);
  }
  buf.finish(0.0f, cfg.gamma, cfg.gae_lambda);
  std::int64_t index = 0;
  const double t = bestOf(3, [&] { ppo.update(buf, index++, cfg.learning_rate); });
  const double flops = double(cfg.epochs) * cfg.buffer *
                       (mlpFlopsPerSample(obs, cfg.hidden, actions) + mlpFlopsPerSample(obs, cfg.hidden, 1));
  const double gf = flops / t / 1e9;
  rep.figure("ppo_update_gflops", gf, "GFLOP/s",
             "\"buffer\":3072,\"minibatch\":768,\"obs\":100,\"actions\":5,\"epochs\":2,\"gemm_gflops\":" +
                 std::to_string(g) + ",\"fraction_of_gemm\":" + std::to_string(gf / g) + ",\"target_fraction\":0.5");
  rep.figure("ppo_update_ms_per_epoch", t * 1e3 / cfg.epochs, "ms", "\"buffer\":3072,\"minibatch\":768");
});

bench::Register gridworld("rl_train_gridworld", [](bench::Report& rep) {
  rl::test::Gridworld env;
  rl::PpoConfig cfg;  // Table II throughout, 20 epochs included
  rl::Ppo ppo(env.observationSize(), env.numActions(), cfg, 3);
  rl::Collector col(4);
  col.restore(env);
  rl::RolloutBuffer buf(cfg.buffer, env.observationSize(), env.numActions());
  std::int64_t index = 0;
  double collect_s = 1e30;
  const double t = bestOf(2, [&] {
    core::Rng rng(std::uint64_t(index) + 5);
    const auto t0 = Clock::now();
    col.collect(env, ppo.model(), buf, cfg, rng);
    collect_s = std::min(collect_s, std::chrono::duration<double>(Clock::now() - t0).count());
    ppo.update(buf, index++, cfg.learning_rate);
  });
  rep.figure("rl_train_gridworld_steps_per_s", cfg.buffer / t, "steps/s",
             "\"buffer\":3072,\"minibatch\":768,\"epochs\":20,\"hidden\":\"256x256\"");
  rep.figure("rl_rollout_gridworld_steps_per_s", cfg.buffer / collect_s, "steps/s",
             "\"what\":\"policy forward + env step, no update\"");
});

}  // namespace
