#include "env/oracle.hpp"

#include "core/error.hpp"
#include "env/greedy.hpp"
#include "env/lawnmower.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

namespace shm::env {

long doneStep(const TrafficForecast& f, int cell, long arrive, long last) {
  for (long k = arrive; k <= last; ++k) {
    if (!f.busy(k, cell)) return k;
    if (k >= arrive + 2 && !f.stands(k - 1, cell) && !f.stands(k, cell)) return k;
  }
  return -1;
}

OracleSurvey oracleSurvey(const OracleWorld& w, const EpisodeState& s, long step) {
  OracleSurvey o;
  o.uav = s.uav;
  o.step = step;
  const size_t n = size_t(w.grid->count());
  o.done.assign(n, 1);
  o.queued.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    if (!(*w.surveyable)[i]) continue;
    o.done[i] = s.complete[i] || s.given_up[i];
    o.queued[i] = s.queued[i];
  }
  return o;
}

OracleSearch oracleSearch(const OracleWorld& w, const OracleSurvey& o) {
  const deck::Grid& g = *w.grid;
  const size_t n = size_t(g.count());
  OracleSearch r{std::vector<long>(n, -1), std::vector<char>(n, 0), std::vector<int>(n, -1)};
  using Item = std::pair<long, int>;  // (ready step, grid index), the earliest first, ties by index
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const int start = g.index(o.uav);
  r.ready[size_t(start)] = o.step;
  open.push({o.step, start});
  std::vector<char> closed(n, 0);
  while (!open.empty()) {
    const auto [at, u] = open.top();
    open.pop();
    if (closed[size_t(u)]) continue;
    closed[size_t(u)] = 1;
    for (Action a : kMoves) {
      const deck::Cell c = target(g.cell(u), a);
      if (!g.inside(c)) continue;
      const int v = g.index(c);
      if (!(*w.flyable)[size_t(v)] || closed[size_t(v)]) continue;
      // Alg. 1 on arrival: an unfinished cell under traffic holds the UAV until it is done
      // (doneStep) or for delta pauses (a skip).
      const long arrive = at + w.move_steps;
      long ready = arrive;
      bool finishes = false;
      if (!o.done[size_t(v)]) {
        const long done = doneStep(*w.forecast, v, arrive, arrive + w.pause_limit);
        finishes = done >= 0;
        ready = finishes ? done : arrive + w.pause_limit;
      }
      if (r.ready[size_t(v)] >= 0 && r.ready[size_t(v)] <= ready) continue;
      r.ready[size_t(v)] = ready;
      r.finishes[size_t(v)] = finishes;
      r.parent[size_t(v)] = u;
      open.push({ready, v});
    }
  }
  return r;
}

std::vector<int> oracleCandidates(const OracleWorld& w, const OracleSurvey& o, const OracleSearch& r) {
  const deck::Grid& g = *w.grid;
  const int start = g.index(o.uav);
  std::vector<int> out;
  for (int i = 0; i < g.count(); ++i)
    if (i != start && !o.done[size_t(i)] && r.ready[size_t(i)] >= 0) out.push_back(i);
  // Done there first; of the skips, a cell not yet queued before one whose skip gives it up.
  const auto rank = [&](int i) { return std::make_tuple(r.finishes[size_t(i)] ? 0 : o.queued[size_t(i)] ? 2 : 1, r.ready[size_t(i)], i); };
  std::sort(out.begin(), out.end(), [&](int a, int b) { return rank(a) < rank(b); });
  return out;
}

OracleSurvey oracleFly(const OracleWorld& w, const OracleSurvey& o, const OracleSearch& r, int cell) {
  OracleSurvey next = o;
  for (int v = cell; v >= 0 && v != w.grid->index(o.uav); v = r.parent[size_t(v)]) {
    const size_t k = size_t(v);
    if (next.done[k]) continue;
    if (r.finishes[k] || next.queued[k]) {
      next.done[k] = 1;  // done, or given up on its second skip
      next.queued[k] = 0;
    } else {
      next.queued[k] = 1;
    }
  }
  next.uav = w.grid->cell(cell);
  next.step = r.ready[size_t(cell)];
  return next;
}

namespace {

int givenUpBetween(const OracleSurvey& from, const OracleSurvey& to, const OracleSearch& r, const deck::Grid& g, int cell) {
  int n = 0;
  for (int v = cell; v >= 0 && v != g.index(from.uav); v = r.parent[size_t(v)])
    n += !from.done[size_t(v)] && !r.finishes[size_t(v)] && from.queued[size_t(v)] && to.done[size_t(v)];
  return n;
}

}  // namespace

OracleOutcome oracleRollout(const OracleWorld& w, OracleSurvey o) {
  OracleOutcome out{0, o.step};
  for (;;) {
    const OracleSearch r = oracleSearch(w, o);
    const std::vector<int> next = oracleCandidates(w, o, r);
    if (next.empty()) break;
    OracleSurvey after = oracleFly(w, o, r, next.front());
    out.given_up += givenUpBetween(o, after, r, *w.grid, next.front());
    o = std::move(after);
    out.finish_step = o.step;
  }
  return out;
}

std::vector<deck::Cell> oraclePath(const OracleWorld& w, const OracleSurvey& o, int candidates) {
  const OracleSearch r = oracleSearch(w, o);
  const std::vector<int> next = oracleCandidates(w, o, r);
  if (next.empty()) return {};
  int best = next.front();
  OracleOutcome bestOutcome;
  for (int i = 0; i < std::min<int>(candidates, int(next.size())); ++i) {
    const OracleSurvey after = oracleFly(w, o, r, next[size_t(i)]);
    OracleOutcome outcome = oracleRollout(w, after);
    outcome.given_up += givenUpBetween(o, after, r, *w.grid, next[size_t(i)]);
    if (i == 0 || outcome < bestOutcome) best = next[size_t(i)], bestOutcome = outcome;
  }
  std::vector<deck::Cell> way;
  for (int v = best; v >= 0; v = r.parent[size_t(v)]) way.push_back(w.grid->cell(v));
  std::reverse(way.begin(), way.end());
  return way;
}

void OraclePolicy::prepare(std::uint64_t seed) {
  forecast_ = env_.forecastTraffic(seed, env_.spec().env.oracle_horizon_s);
  prepared_ = seed;
  ready_ = true;
  misses_ = 0;
}

int OraclePolicy::act(const rl::Observation&, const rl::ActionMask& mask, core::Rng&) {
  const EpisodeState& s = env_.state();
  if (!ready_ || env_.episode().seed != prepared_)
    throw core::Error("oracle", "episode " + std::to_string(env_.episode().seed) +
                                    " was not prepared: call OraclePolicy::prepare(seed) before reset(seed)");
  const long step = std::lround(s.time_s / forecast_.step_s);
  if (step < long(forecast_.cells.size()) && forecast_.cells[size_t(step)] != s.traffic) ++misses_;
  if (mask[size_t(Action::Pause)]) return int(Action::Pause);  // Alg. 1 holds the UAV here
  const deck::Grid& g = env_.deck().grid;
  const double move_s = stepDuration(Action::Up, g.cell_m, env_.spec().uav.max_speed_mps, forecast_.step_s);
  const OracleWorld world{&g, &env_.flyable(), &env_.deck().surveyable, &forecast_,
                          traffic::stepsFor(move_s, forecast_.step_s), env_.spec().env.pause_limit};
  return firstMove(oraclePath(world, oracleSurvey(world, s, step), kCandidates), mask);
}

}  // namespace shm::env
