#include "env/lawnmower.hpp"

#include <algorithm>
#include <deque>
#include <limits>

namespace shm::env {

std::vector<deck::Cell> serpentineOrder(const deck::DeckModel& model) {
  const deck::Grid& g = model.grid;
  std::vector<int> rows;
  for (int r = model.base.row; r < g.rows; ++r) rows.push_back(r);
  for (int r = model.base.row - 1; r >= 0; --r) rows.push_back(r);
  // The first row runs away from the base's side of the deck, so the sweep starts where the UAV is.
  bool forward = model.base.col <= g.cols / 2;
  std::vector<deck::Cell> out;
  for (int r : rows) {
    for (int k = 0; k < g.cols; ++k) {
      const deck::Cell c{forward ? k : g.cols - 1 - k, r};
      if (model.surveyable[size_t(g.index(c))]) out.push_back(c);
    }
    forward = !forward;
  }
  return out;
}

FlyableWays searchFlyable(const deck::Grid& grid, const std::vector<char>& flyable, const deck::Cell& from) {
  FlyableWays w{std::vector<int>(size_t(grid.count()), -1), std::vector<int>(size_t(grid.count()), -1)};
  const int start = grid.index(from);
  w.parent[size_t(start)] = start;
  w.hops[size_t(start)] = 0;
  std::deque<int> open{start};
  while (!open.empty()) {
    const int i = open.front();
    open.pop_front();
    for (Action a : kMoves) {
      const deck::Cell n = target(grid.cell(i), a);
      if (!grid.inside(n)) continue;
      const int j = grid.index(n);
      if (w.parent[size_t(j)] >= 0 || !flyable[size_t(j)]) continue;
      w.parent[size_t(j)] = i;
      w.hops[size_t(j)] = w.hops[size_t(i)] + 1;
      open.push_back(j);
    }
  }
  return w;
}

std::vector<deck::Cell> wayTo(const deck::Grid& grid, const FlyableWays& ways, const deck::Cell& to) {
  const int goal = grid.index(to);
  if (ways.parent[size_t(goal)] < 0) return {};
  std::vector<deck::Cell> path;
  int i = goal;
  for (; ways.parent[size_t(i)] != i; i = ways.parent[size_t(i)]) path.push_back(grid.cell(i));
  path.push_back(grid.cell(i));
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<deck::Cell> shortestPath(const deck::Grid& grid, const std::vector<char>& flyable, const deck::Cell& from,
                                     const deck::Cell& to) {
  if (!grid.inside(from) || !grid.inside(to)) return {};
  return wayTo(grid, searchFlyable(grid, flyable, from), to);
}

LawnmowerPolicy::LawnmowerPolicy(const InspectionEnv& env) : env_(env), order_(serpentineOrder(env.deck())) {}

deck::Cell LawnmowerPolicy::goal() const {
  const EpisodeState& s = env_.state();
  const deck::Grid& g = env_.deck().grid;
  for (const deck::Cell& c : order_)
    if (!s.visited[size_t(g.index(c))]) return c;
  // Sweep done: the nearest unfinished cell, the queue's order breaking ties. The current cell
  // comes last, so a cell skipped again is left for the others first.
  std::vector<int> todo = s.revisit_queue;
  for (size_t i = 0; i < s.complete.size(); ++i)
    if (env_.deck().surveyable[i] && !s.complete[i] && !s.given_up[i] &&
        std::find(todo.begin(), todo.end(), int(i)) == todo.end())
      todo.push_back(int(i));
  deck::Cell best = s.uav;
  size_t best_len = std::numeric_limits<size_t>::max();
  for (int i : todo) {
    const deck::Cell c = g.cell(i);
    if (c == s.uav) continue;
    const size_t len = shortestPath(g, env_.flyable(), s.uav, c).size();
    if (len > 0 && len < best_len) best = c, best_len = len;
  }
  return best;
}

int LawnmowerPolicy::act(const rl::Observation&, const rl::ActionMask& mask, core::Rng&) {
  const deck::Cell here = env_.state().uav;
  const deck::Cell to = goal();
  const std::vector<deck::Cell> path =
      to == here ? std::vector<deck::Cell>{} : shortestPath(env_.deck().grid, env_.flyable(), here, to);
  if (path.size() >= 2) return int(moveBetween(here, path[1]));
  // Nowhere to go: wait if the rule allows it, else take any move (the mask always has one).
  if (mask[size_t(Action::Pause)]) return int(Action::Pause);
  return int(std::find(mask.begin(), mask.end(), true) - mask.begin());
}

}  // namespace shm::env
