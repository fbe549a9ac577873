#include "env/greedy.hpp"

#include "env/lawnmower.hpp"

#include <algorithm>
#include <deque>
#include <limits>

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
  // Class 0: free now; 1: traffic now; 2: queued for a revisit (skipped before).
  std::vector<deck::Cell> best;
  int best_class = 3;
  for (int i = 0; i < g.count(); ++i) {
    const size_t k = size_t(i);
    if (!surveyable[k] || s.complete[k] || s.given_up[k]) continue;
    const deck::Cell c = g.cell(i);
    if (c == s.uav) continue;
    const int cls = s.queued[k] ? 2 : s.traffic[k] ? 1 : 0;
    if (cls > best_class) continue;
    std::vector<deck::Cell> path;
    if (cls == 0) path = shortestPath(g, clear, s.uav, c);
    if (path.empty()) path = shortestPath(g, flyable, s.uav, c);
    if (path.empty()) continue;
    if (cls < best_class || path.size() < best.size()) best = std::move(path), best_class = cls;
  }
  return best;
}

std::vector<deck::Cell> wayToWork(const deck::Grid& g, const std::vector<char>& flyable, const std::vector<char>& surveyable,
                                  const EpisodeState& s) {
  // One breadth-first search from the UAV gives every cell's distance and way (the same ways as
  // shortestPath: same expansion order).
  const int n = g.count(), start = g.index(s.uav);
  std::vector<int> parent(size_t(n), -1), dist(size_t(n), -1);
  parent[size_t(start)] = start;
  dist[size_t(start)] = 0;
  std::deque<int> open{start};
  while (!open.empty()) {
    const int i = open.front();
    open.pop_front();
    for (Action a : kMoves) {
      const deck::Cell c = target(g.cell(i), a);
      if (!g.inside(c)) continue;
      const int j = g.index(c);
      if (parent[size_t(j)] >= 0 || !flyable[size_t(j)]) continue;
      parent[size_t(j)] = i;
      dist[size_t(j)] = dist[size_t(i)] + 1;
      open.push_back(j);
    }
  }
  int best = -1;
  for (int i = 0; i < n; ++i) {
    const size_t k = size_t(i);
    if (i == start || dist[k] < 0 || !surveyable[k] || s.complete[k] || s.given_up[k]) continue;
    if (best < 0) {
      best = i;
      continue;
    }
    const size_t b = size_t(best);
    if (s.queued[k] != s.queued[b] ? !s.queued[k] : dist[k] < dist[b]) best = i;
  }
  if (best < 0) return {};
  std::vector<deck::Cell> way;
  for (int i = best; i != start; i = parent[size_t(i)]) way.push_back(g.cell(i));
  way.push_back(s.uav);
  std::reverse(way.begin(), way.end());
  return way;
}

int GreedyPolicy::act(const rl::Observation&, const rl::ActionMask& mask, core::Rng&) {
  const EpisodeState& s = env_.state();
  const std::vector<deck::Cell> path = greedyPath(env_.deck().grid, env_.flyable(), env_.deck().surveyable, s);
  if (path.size() >= 2) return int(moveBetween(s.uav, path[1]));
  if (mask[size_t(Action::Pause)]) return int(Action::Pause);
  return int(std::find(mask.begin(), mask.end(), true) - mask.begin());
}

}  // namespace shm::env
