#include "rl/evaluate.hpp"

#include "core/error.hpp"
#include "rl/seeds.hpp"

namespace shm::rl {

EvalResult runEpisodes(Env& env, Policy& policy, int episodes, std::uint64_t seed, long max_steps) {
  EvalResult res;
  for (int e = 0; e < episodes; ++e) {
    Observation obs = env.reset(deriveSeed(seed, Stream::Eval, std::uint64_t(e)));
    core::Rng rng(deriveSeed(seed, Stream::Rollout, ~std::uint64_t(e)));
    EpisodeRecord rec;
    for (;;) {
      if (rec.length >= max_steps)
        throw core::Error("rl", "evaluation: episode " + std::to_string(e) + " did not end within " +
                                    std::to_string(max_steps) + " steps");
      StepResult r = env.step(policy.act(obs, env.actionMask(), rng));
      rec.reward += r.reward;
      ++rec.length;
      if (r.terminated || r.truncated) {
        rec.info = std::move(r.info);
        break;
      }
      obs = std::move(r.observation);
    }
    res.mean_reward += rec.reward / episodes;
    res.mean_length += double(rec.length) / episodes;
    res.episodes.push_back(std::move(rec));
  }
  return res;
}

}  // namespace shm::rl
