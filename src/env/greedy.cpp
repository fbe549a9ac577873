#include "env/greedy.hpp"

#include "env/lawnmower.hpp"

#include <algorithm>

namespace shm::env {

namespace {

// The nearest work in the first non-empty class of (not blocked, not queued), (blocked, not queued),
// (queued), where `blocked` marks cells by grid index. Entering an unfinished cell with traffic
// costs Alg. 1's pauses, so the way to a cell of the first class goes round unfinished blocked
// cells where it can; the way to the others need not.
std::vector<deck::Cell> nearestWork(const deck::Grid& g, const std::vector<char>& flyable, const std::vector<char>& surveyable,
                                    const EpisodeState& s, const std::vector<std::uint8_t>& blocked) {
  std::vector<char> clear = flyable;
  for (int i = 0; i < g.count(); ++i) {
    const size_t k = size_t(i);
    if (surveyable[k] && blocked[k] && !s.complete[k] && !s.given_up[k]) clear[k] = 0;
  }
  // Two searches from the UAV give every cell's way, round blocked cells and straight over them.
  const FlyableWays round = searchFlyable(g, clear, s.uav), over = searchFlyable(g, flyable, s.uav);
  int best = -1, best_class = 3, best_hops = 0;
  bool best_round = false;
  for (int i = 0; i < g.count(); ++i) {
    const size_t k = size_t(i);
    if (!surveyable[k] || s.complete[k] || s.given_up[k]) continue;
    if (g.cell(i) == s.uav) continue;
    const int cls = s.queued[k] ? 2 : blocked[k] ? 1 : 0;
    if (cls > best_class) continue;
    const bool via_round = cls == 0 && round.hops[k] >= 0;
    const int hops = via_round ? round.hops[k] : over.hops[k];
    if (hops < 0) continue;
    if (cls < best_class || hops < best_hops) best = i, best_class = cls, best_hops = hops, best_round = via_round;
  }
  return best < 0 ? std::vector<deck::Cell>{} : wayTo(g, best_round ? round : over, g.cell(best));
}

}  // namespace

std::vector<deck::Cell> greedyPath(const deck::Grid& g, const std::vector<char>& flyable, const std::vector<char>& surveyable,
                                   const EpisodeState& s) {
  return nearestWork(g, flyable, surveyable, s, s.traffic);
}

std::vector<deck::Cell> wayToWork(const deck::Grid& g, const std::vector<char>& flyable, const std::vector<char>& surveyable,
                                  const EpisodeState& s) {
  return nearestWork(g, flyable, surveyable, s, s.standing);
}

int firstMove(const std::vector<deck::Cell>& path, const rl::ActionMask& mask) {
  if (path.size() >= 2) return int(moveBetween(path[0], path[1]));
  if (mask[size_t(Action::Pause)]) return int(Action::Pause);
  return int(std::find(mask.begin(), mask.end(), true) - mask.begin());
}

int GreedyPolicy::act(const rl::Observation&, const rl::ActionMask& mask, core::Rng&) {
  return firstMove(greedyPath(env_.deck().grid, env_.flyable(), env_.deck().surveyable, env_.state()), mask);
}

int QueueAwarePolicy::act(const rl::Observation&, const rl::ActionMask& mask, core::Rng&) {
  return firstMove(wayToWork(env_.deck().grid, env_.flyable(), env_.deck().surveyable, env_.state()), mask);
}

}  // namespace shm::env
