#include "rl/conformance.hpp"

#include "core/rng.hpp"
#include "rl/seeds.hpp"

#include <cmath>
#include <cstring>
#include <exception>

namespace shm::rl {
namespace {

// Everything an episode showed the caller, for the bitwise replay comparison.
struct Trajectory {
  std::vector<Observation> observations;
  std::vector<ActionMask> masks;
  std::vector<int> actions;
  std::vector<double> rewards;
  std::vector<int> ends;  // 0 running, 1 terminated, 2 truncated, 3 both
};

bool sameBits(const Observation& a, const Observation& b) {
  return a.size() == b.size() && (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(float) * std::size_t(a.size())) == 0);
}

class Checker {
public:
  Checker(Env& env, ConformanceResult& out) : env_(env), out_(out) {}

  // Runs one episode, with the actions drawn from `rng` (record) or taken from `replay`.
  Trajectory run(std::uint64_t seed, int max_steps, core::Rng& rng, const Trajectory* replay, const std::string& tag) {
    Trajectory t;
    observe(env_.reset(seed), t, tag + " reset");
    for (int step = 0;; ++step) {
      if (step >= max_steps) {
        fail(tag + ": no end within " + std::to_string(max_steps) + " steps");
        break;
      }
      const ActionMask mask = env_.actionMask();
      t.masks.push_back(mask);
      std::vector<int> valid;
      for (std::size_t a = 0; a < mask.size(); ++a)
        if (mask[a]) valid.push_back(int(a));
      if (int(mask.size()) != env_.numActions()) {
        fail(tag + " step " + std::to_string(step) + ": mask has " + std::to_string(mask.size()) + " flags for " +
             std::to_string(env_.numActions()) + " actions");
        break;
      }
      if (valid.empty()) {
        fail(tag + " step " + std::to_string(step) + ": no valid action");
        break;
      }
      int action;
      if (replay) {
        if (std::size_t(step) >= replay->actions.size()) {
          fail(tag + ": the replay runs longer than the original episode");
          break;
        }
        action = replay->actions[std::size_t(step)];
      } else {
        action = valid[std::size_t(rng.index(valid.size()))];
      }
      t.actions.push_back(action);
      const StepResult r = env_.step(action);
      observe(r.observation, t, tag + " step " + std::to_string(step));
      t.rewards.push_back(r.reward);
      if (!std::isfinite(r.reward)) fail(tag + " step " + std::to_string(step) + ": reward " + std::to_string(r.reward));
      t.ends.push_back((r.terminated ? 1 : 0) + (r.truncated ? 2 : 0));
      if (r.terminated || r.truncated) break;
    }
    return t;
  }

  void fail(const std::string& what) {
    if (out_.failures.size() < 20) out_.failures.push_back(what);  // the first few say enough
  }

private:
  void observe(const Observation& o, Trajectory& t, const std::string& where) {
    if (o.size() != env_.observationSize())
      fail(where + ": observation has " + std::to_string(o.size()) + " values, observationSize() is " +
           std::to_string(env_.observationSize()));
    else if (!o.allFinite())
      fail(where + ": observation holds a non-finite value");
    t.observations.push_back(o);
  }

  Env& env_;
  ConformanceResult& out_;
};

}  // namespace

std::string ConformanceResult::report() const {
  std::string s;
  for (const std::string& f : failures) s += f + "\n";
  return s;
}

ConformanceResult checkConformance(Env& env, const ConformanceOptions& opts) {
  ConformanceResult res;
  Checker check(env, res);
  try {
    if (env.observationSize() <= 0) check.fail("observationSize() is " + std::to_string(env.observationSize()));
    if (env.numActions() <= 0) check.fail("numActions() is " + std::to_string(env.numActions()));
    if (!res.ok()) return res;
    for (int e = 0; e < opts.episodes; ++e) {
      const std::uint64_t seed = deriveSeed(opts.seed, Stream::Episode, std::uint64_t(e));
      core::Rng rng(deriveSeed(opts.seed, Stream::Rollout, std::uint64_t(e)));
      const std::string tag = "episode " + std::to_string(e) + " (seed " + std::to_string(seed) + ")";
      const Trajectory first = check.run(seed, opts.max_steps, rng, nullptr, tag);
      ++res.episodes;
      res.steps += long(first.actions.size());
      if (!res.ok()) return res;
      const Trajectory again = check.run(seed, opts.max_steps, rng, &first, tag + " replay");
      if (!res.ok()) return res;
      const std::size_t n = std::min(first.observations.size(), again.observations.size());
      for (std::size_t i = 0; i < n; ++i)
        if (!sameBits(first.observations[i], again.observations[i])) {
          check.fail(tag + ": replay differs in observation " + std::to_string(i));
          break;
        }
      if (first.rewards != again.rewards) check.fail(tag + ": replay differs in rewards");
      if (first.masks != again.masks) check.fail(tag + ": replay differs in action masks");
      if (first.ends != again.ends || first.observations.size() != again.observations.size())
        check.fail(tag + ": replay ends differently");
      if (!res.ok()) return res;
    }
  } catch (const std::exception& ex) {
    check.fail(std::string("the environment threw: ") + ex.what());
  }
  return res;
}

}  // namespace shm::rl
