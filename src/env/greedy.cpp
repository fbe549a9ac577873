#include "env/greedy.hpp"

#include "env/lawnmower.hpp"

#include <algorithm>

namespace shm::env {

std::vector<deck::Cell> greedyPath(const deck::Grid& g, const std::vector<char>& flyable, const std::vector<char>& surveyable,
                                   const EpisodeState& s) {
  // Entering an unfinished cell with traffic costs Alg. 1's pauses, so the way to a free cell
  // goes round such cells (the goal aside); the way to an occupied or queued one need not.
  std::vector<char> clear = flyable;
  for (int i = 0; i < g.count(); ++i) {
    const size_t k = size_t(i);
    if (surveyable[k] && s.traffic[k] && !s.complete[k] && !s.given_up[k]) clear[k] = 0;
  }
  // Two searches from the UAV give every cell's way, round traffic and straight over it.
  const FlyableWays round = searchFlyable(g, clear, s.uav), over = searchFlyable(g, flyable, s.uav);
  // Class 0: free now; 1: traffic now; 2: queued for a revisit (skipped before).
  int best = -1, best_class = 3, best_hops = 0;
  bool best_round = false;
  for (int i = 0; i < g.count(); ++i) {
    const size_t k = size_t(i);
    if (!surveyable[k] || s.complete[k] || s.given_up[k]) continue;
    if (g.cell(i) == s.uav) continue;
    const int cls = s.queued[k] ? 2 : s.traffic[k] ? 1 : 0;
    if (cls > best_class) continue;
    const bool via_round = cls == 0 && round.hops[k] >= 0;
    const int hops = via_round ? round.hops[k] : over.hops[k];
    if (hops < 0) continue;
    if (cls < best_class || hops < best_hops) best = i, best_class = cls, best_hops = hops, best_round = via_round;
  }
  return best < 0 ? std::vector<deck::Cell>{} : wayTo(g, best_round ? round : over, g.cell(best));
}

std::vector<deck::Cell> wayToWork(const deck::Grid& g, const std::vector<char>& flyable, const std::vector<char>& surveyable,
                                  const EpisodeState& s) {
  // One search from the UAV gives every cell's distance and way.
  const FlyableWays ways = searchFlyable(g, flyable, s.uav);
  const int start = g.index(s.uav);
  int best = -1;
  for (int i = 0; i < g.count(); ++i) {
    const size_t k = size_t(i);
    if (i == start || ways.hops[k] < 0 || !surveyable[k] || s.complete[k] || s.given_up[k]) continue;
    if (best < 0) {
      best = i;
      continue;
    }
    const size_t b = size_t(best);
    if (s.queued[k] != s.queued[b] ? !s.queued[k] : ways.hops[k] < ways.hops[b]) best = i;
  }
  return best < 0 ? std::vector<deck::Cell>{} : wayTo(g, ways, g.cell(best));
}

int GreedyPolicy::act(const rl::Observation&, const rl::ActionMask& mask, core::Rng&) {
  const EpisodeState& s = env_.state();
  const std::vector<deck::Cell> path = greedyPath(env_.deck().grid, env_.flyable(), env_.deck().surveyable, s);
  if (path.size() >= 2) return int(moveBetween(s.uav, path[1]));
  if (mask[size_t(Action::Pause)]) return int(Action::Pause);
  return int(std::find(mask.begin(), mask.end(), true) - mask.begin());
}

}  // namespace shm::env
