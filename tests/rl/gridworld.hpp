#pragma once
// A small rl::Env for the learner's tests: a 5 x 5 grid with a wall row that has one gap, a goal in
// the bottom-right corner and a start drawn from the reset seed. Reward -1 per step and +20 on
// reaching the goal; moves into walls or off the grid are masked; episodes are truncated after 40
// steps. Its optimum is known exactly (20 - shortest path length, by BFS), which is what the PPO
// learning test measures against. GridTeacher flies those shortest paths: the scripted teacher of
// the behaviour-cloning and kickstarting tests.

#include "core/error.hpp"
#include "core/rng.hpp"
#include "rl/env.hpp"
#include "rl/policy.hpp"

#include <array>
#include <deque>
#include <string>

namespace shm::rl::test {

class Gridworld final : public Env {
public:
  static constexpr int kSize = 5, kCells = kSize * kSize, kGoal = kCells - 1, kLimit = 40;

  Observation reset(std::uint64_t seed) override {
    core::Rng rng(seed);
    do pos_ = int(rng.index(kCells));
    while (wall(pos_) || pos_ == kGoal);
    steps_ = 0;
    done_ = false;
    return observe();
  }

  StepResult step(int action) override {
    if (done_) throw core::Error("gridworld", "step() after the episode ended");
    if (action < 0 || action >= 5 || !actionMask()[std::size_t(action)])
      throw core::Error("gridworld", "invalid action " + std::to_string(action));
    pos_ = target(pos_, action);
    ++steps_;
    StepResult r;
    r.terminated = pos_ == kGoal;
    r.truncated = !r.terminated && steps_ >= kLimit;
    r.reward = r.terminated ? 19.0 : -1.0;
    r.info["steps"] = steps_;
    done_ = r.terminated || r.truncated;
    r.observation = observe();
    return r;
  }

  ActionMask actionMask() const override { return maskOf(pos_); }
  int observationSize() const override { return kCells; }
  int numActions() const override { return 5; }

  /// The best return from the start that reset(seed) picks: 20 minus the BFS distance to the goal.
  double optimalReturn(std::uint64_t seed) {
    reset(seed);
    return 20.0 - distances()[std::size_t(pos_)];
  }

  /// Whether a start or a visit can put the agent in `cell` (not the wall; the goal ends the episode).
  static bool visitable(int cell) { return !wall(cell) && cell != kGoal; }

  /// The first move (0-3) of a shortest path from `cell` to the goal, lowest action index on ties.
  static int shortestMove(int cell) {
    const std::array<int, kCells> dist = distances();
    for (int a = 0; a < 4; ++a) {
      const int n = target(cell, a);
      if (n >= 0 && dist[std::size_t(n)] == dist[std::size_t(cell)] - 1) return a;
    }
    throw core::Error("gridworld", "no way to the goal from cell " + std::to_string(cell));
  }

  /// The one-hot observation of `cell`.
  static Observation observationOf(int cell) {
    Observation o = Observation::Zero(kCells);
    o[cell] = 1.0f;
    return o;
  }

  /// The action mask in `cell`.
  static ActionMask maskOf(int cell) {
    ActionMask m(5);
    for (int a = 0; a < 5; ++a) m[std::size_t(a)] = target(cell, a) != -1;
    return m;
  }

private:
  // BFS distances to the goal (moves are symmetric, so BFS from the goal gives distances to it).
  static std::array<int, kCells> distances() {
    std::array<int, kCells> dist;
    dist.fill(-1);
    dist[kGoal] = 0;
    std::deque<int> q{kGoal};
    while (!q.empty()) {
      const int c = q.front();
      q.pop_front();
      for (int a = 0; a < 4; ++a) {
        const int n = target(c, a);
        if (n >= 0 && dist[std::size_t(n)] < 0) {
          dist[std::size_t(n)] = dist[std::size_t(c)] + 1;
          q.push_back(n);
        }
      }
    }
    return dist;
  }

  // Row 2 is a wall except for column 3.
  static bool wall(int cell) { return cell / kSize == 2 && cell % kSize != 3; }
  // The cell `action` (0 up, 1 down, 2 left, 3 right, 4 stay) leads to, or -1 if blocked.
  static int target(int cell, int action) {
    int y = cell / kSize, x = cell % kSize;
    if (action == 0) --y;
    if (action == 1) ++y;
    if (action == 2) --x;
    if (action == 3) ++x;
    if (x < 0 || y < 0 || x >= kSize || y >= kSize || wall(y * kSize + x)) return -1;
    return y * kSize + x;
  }
  Observation observe() const { return observationOf(pos_); }

  int pos_ = 0, steps_ = 0;
  bool done_ = false;
};

/// The gridworld's scripted teacher: the shortest path's first move from the observed cell.
class GridTeacher final : public Policy {
public:
  int act(const Observation& obs, const ActionMask&, core::Rng&) override {
    Eigen::Index cell = 0;
    obs.maxCoeff(&cell);
    ++calls;
    return Gridworld::shortestMove(int(cell));
  }
  int calls = 0;  ///< actions asked of it
};

}  // namespace shm::rl::test
