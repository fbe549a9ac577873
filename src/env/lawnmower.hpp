#pragma once
// The classical plan an inspector flies: a serpentine (boustrophedon) sweep over the grid, row by
// row along the deck, then back to every skipped cell by the shortest path. It obeys the same
// pause/skip rule as any policy because the env enforces it: the lawnmower asks for its next move
// and the env turns it into a pause while traffic hides an unfinished cell. On an obstacle-free
// grid of n cells it needs exactly n - 1 moves, the lower bound a learnt policy is measured against.

#include "deck/deck_model.hpp"
#include "env/action.hpp"
#include "env/inspection_env.hpp"
#include "rl/policy.hpp"

#include <vector>

namespace shm::env {

/// The surveyable cells in serpentine order from the base: along +x on the base's row, back
/// along -x on the next, and so on over the rows above the base, then over those below it.
std::vector<deck::Cell> serpentineOrder(const deck::DeckModel& model);

/// A breadth-first search over `flyable` cells from one cell (4-connected, moves in action order).
struct FlyableWays {
  std::vector<int> parent;  ///< per grid index, the previous cell on a shortest way; the start's own index; -1 unreached
  std::vector<int> hops;    ///< per grid index, moves from the start; -1 unreached
};

/// Every shortest way from `from` over `flyable` cells (`from` must be inside the grid).
FlyableWays searchFlyable(const deck::Grid& grid, const std::vector<char>& flyable, const deck::Cell& from);

/// The way to `to` that `ways` holds, both ends included; empty when `to` was not reached.
std::vector<deck::Cell> wayTo(const deck::Grid& grid, const FlyableWays& ways, const deck::Cell& to);

/// Shortest 4-connected path over `flyable` cells from `from` to `to`, both ends included; empty
/// when `to` cannot be reached.
std::vector<deck::Cell> shortestPath(const deck::Grid& grid, const std::vector<char>& flyable, const deck::Cell& from,
                                     const deck::Cell& to);

class LawnmowerPolicy final : public rl::Policy {
public:
  /// Flies the deck of `env`, reading its state (which must outlive the policy) on every call.
  explicit LawnmowerPolicy(const InspectionEnv& env);

  /// The first move towards the next unvisited cell of the sweep or, after the sweep, towards the
  /// nearest cell left incomplete (the current one only when it is the last); pause when nothing is
  /// left or nothing is reachable. Ignores `obs` and `rng`.
  int act(const rl::Observation& obs, const rl::ActionMask& mask, core::Rng& rng) override;

  /// The cell it is heading for now (the current cell when none).
  deck::Cell goal() const;

private:
  const InspectionEnv& env_;
  std::vector<deck::Cell> order_;
};

}  // namespace shm::env
