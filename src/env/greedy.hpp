#pragma once
// The greedy baseline, a stronger one than the lawnmower under traffic: fly to the nearest
// unfinished cell that has no traffic now, leaving occupied cells, and cells already queued for a
// revisit, for last. Nearest is by the shortest flyable path (lawnmower.hpp's shortestPath), ties
// broken by grid index. It obeys Alg. 1 like any policy (the env enforces the pause/skip rule), so
// it waits only where it must: where it arrives and traffic has come since. The queue-aware rule
// beside it is the observation's way to work: the same search, with standing vehicles in place of
// traffic, so it flies past passing traffic and round queues.

#include "env/inspection_env.hpp"
#include "rl/policy.hpp"

namespace shm::env {

/// The way greedy flies from the UAV's cell, both ends included: to the nearest of the surveyable
/// cells neither complete nor given up (the current one aside) in the first non-empty class of
/// (no traffic, not queued), (traffic, not queued), (queued). The way to a free cell goes round
/// unfinished cells with traffic where it can, so greedy does not pause on its way. Empty when no
/// such cell is reachable. `flyable` and `surveyable` are per grid index, like the state's vectors.
std::vector<deck::Cell> greedyPath(const deck::Grid& grid, const std::vector<char>& flyable,
                                   const std::vector<char>& surveyable, const EpisodeState& state);

/// The observation's way to work (observation.hpp): greedyPath's way with standing traffic in place
/// of traffic: to the nearest unfinished cell in the first non-empty class of (no vehicle standing,
/// not queued), (a vehicle standing, not queued), (queued), round unfinished cells where a vehicle
/// stands when it can. Moving traffic leaves a cell within a pause or two; a queue holds it for
/// minutes, so a UAV that sees which vehicles stand goes where they do not. Both ends included;
/// empty when no such cell is reachable. The traffic itself is left to the policy, which sees it.
std::vector<deck::Cell> wayToWork(const deck::Grid& grid, const std::vector<char>& flyable,
                                  const std::vector<char>& surveyable, const EpisodeState& state);

class GreedyPolicy final : public rl::Policy {
public:
  /// Flies the deck of `env`, reading its state (which must outlive the policy) on every call.
  explicit GreedyPolicy(const InspectionEnv& env) : env_(env) {}

  /// The first move of greedyPath(); a pause when the rule allows one and there is nowhere to
  /// go. Ignores `obs` and `rng`.
  int act(const rl::Observation& obs, const rl::ActionMask& mask, core::Rng& rng) override;

private:
  const InspectionEnv& env_;
};

/// The rule the observation shows the policy as its way to work, flown as a policy of its own
/// (--policy queue-aware): greedy that tells standing vehicles from passing ones.
class QueueAwarePolicy final : public rl::Policy {
public:
  /// Flies the deck of `env`, reading its state (which must outlive the policy) on every call.
  explicit QueueAwarePolicy(const InspectionEnv& env) : env_(env) {}

  /// The first move of wayToWork(); a pause when the rule allows one and there is nowhere to go.
  /// Ignores `obs` and `rng`.
  int act(const rl::Observation& obs, const rl::ActionMask& mask, core::Rng& rng) override;

private:
  const InspectionEnv& env_;
};

/// The action of a rule policy: the first move of `path` (from the UAV's cell, both ends
/// included); with no move in it, a pause when `mask` allows one, else the first allowed action.
int firstMove(const std::vector<deck::Cell>& path, const rl::ActionMask& mask);

}  // namespace shm::env
