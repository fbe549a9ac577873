#include "traffic/sumo/deck_search.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace shm::traffic::sumo {

std::vector<Candidate> candidateLanes(const std::vector<LaneGeom>& lanes, const core::BridgeGeometry& deck,
                                      double reach_m) {
  std::vector<Candidate> out;
  for (const LaneGeom& g : lanes) {
    const double m = reach_m + g.half_width_m;
    const double x0 = -m, y0 = -m, x1 = deck.length + m, y1 = deck.breadth + m;
    double lo = 1e300, hi = -1e300, along = 0.0;
    const auto inside = [&](const core::Vec2& p) { return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1; };
    if (g.deck.size() == 1 && inside(g.deck[0])) lo = hi = 0.0;
    for (size_t i = 1; i < g.deck.size(); ++i) {
      // Liang-Barsky: the part of segment a-b inside the grown rectangle.
      const core::Vec2 a = g.deck[i - 1], d = g.deck[i] - a;
      const double len = d.norm();
      double t0 = 0.0, t1 = 1.0;
      bool hit = true;
      for (const auto& [p, q] : {std::pair{-d.x(), a.x() - x0}, std::pair{d.x(), x1 - a.x()},
                                 std::pair{-d.y(), a.y() - y0}, std::pair{d.y(), y1 - a.y()}}) {
        if (p == 0.0) {
          if (q < 0.0) hit = false;
        } else if (p < 0.0) {
          t0 = std::max(t0, q / p);
        } else {
          t1 = std::min(t1, q / p);
        }
      }
      if (hit && t0 <= t1) {
        lo = std::min(lo, along + t0 * len);
        hi = std::max(hi, along + t1 * len);
      }
      along += len;
    }
    if (lo > hi) continue;
    Candidate c;
    c.lane = g.id;
    c.from_m = lo * g.pos_per_shape - 1.0;
    c.to_m = hi * g.pos_per_shape + 1.0;
    c.whole = c.from_m <= 0.0 && c.to_m >= g.length_m;
    out.push_back(std::move(c));
  }
  return out;
}

double contextRadius(const core::BridgeGeometry& deck, double reach_m) {
  const double grow = reach_m + kLateralAllowance_m;
  return std::hypot(0.5 * deck.length + grow, 0.5 * deck.breadth + grow);
}

}  // namespace shm::traffic::sumo
