#include "twin/growth.hpp"

#include "core/checker.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace shm::twin {

namespace {

constexpr double kDaysPerYear = 365.25;

double drawRate(double median, double spread, core::Rng& rng) {
  return median > 0.0 ? median * std::exp(spread * rng.normal()) : 0.0;
}

int poisson(double mean, core::Rng& rng) {
  // Knuth's product of uniforms: the means here are a few per interval.
  const double limit = std::exp(-mean);
  int k = 0;
  for (double p = rng.uniform(); p > limit; p *= rng.uniform()) ++k;
  return k;
}

core::Vec2 centreOf(const deck::Crack& c) {
  const auto [lo, hi] = core::bounds(core::Polygon(c.spine.front().begin(), c.spine.front().end()));
  return 0.5 * (lo + hi);
}

double gap(const deck::Crack& a, const deck::Marking& b) {
  double best = 1e30;
  for (const deck::Stroke& s : b.strokes)
    for (const core::Vec2& p : s.centre) best = std::min(best, deck::distanceTo(a, p));
  return best;
}

bool apart(const deck::Crack& c, const DeckState& s, double separation) {
  for (const TrueCrack& t : s.cracks)
    if (gap(c, t.crack.marking) < separation) return false;
  for (const deck::FalseCrack& f : s.false_cracks)
    if (gap(c, f.marking) < separation) return false;
  return true;
}

}  // namespace

void validate(const GrowthLaw& law, const std::string& origin) {
  GrowthLaw copy = law;  // the rules take the reader's out-parameters; checking changes nothing
  const core::Checker checker("twin", origin);
  visitFields(checker, copy);
}

DeckState initialState(const deck::GroundTruth& placed, const GrowthLaw& law, core::Rng& rng) {
  validate(law);
  DeckState s;
  s.false_cracks = placed.false_cracks;
  for (const deck::Crack& c : placed.cracks) {
    TrueCrack t{s.next_id++, c, 0.0, 0.0, 0.0};
    t.width_rate_per_year = drawRate(law.width_rate_per_year, law.rate_spread, rng);
    t.length_rate_per_year = drawRate(law.length_rate_per_year, law.rate_spread, rng);
    s.cracks.push_back(std::move(t));
  }
  return s;
}

deck::Crack scaled(const deck::Crack& crack, double length_factor, double width_factor) {
  deck::Crack c = crack;
  const core::Vec2 o = centreOf(crack);
  const auto move = [&](core::Vec2& p) { p = o + length_factor * (p - o); };
  for (core::Polyline& l : c.spine) std::for_each(l.begin(), l.end(), move);
  std::for_each(c.bezier.begin(), c.bezier.end(), move);
  for (deck::Stroke& s : c.marking.strokes) {
    std::for_each(s.centre.begin(), s.centre.end(), move);
    for (double& w : s.widths) w *= width_factor;
  }
  for (deck::Fill& f : c.marking.fills) std::for_each(f.outline.begin(), f.outline.end(), move);
  c.length_m *= length_factor;
  c.width_m *= width_factor;
  return c;
}

DeckState grown(const DeckState& state, double days, const deck::DeckModel& model, const config::CrackConfig& cfg,
                const GrowthLaw& law, core::Rng& rng) {
  validate(law);
  if (!std::isfinite(days) || days < 0.0)
    throw core::Error("twin", "growth interval " + std::to_string(days) + " days must be >= 0");
  DeckState s = state;
  s.day += days;
  const double years = days / kDaysPerYear;
  for (TrueCrack& t : s.cracks) {
    const double w = std::exp(t.width_rate_per_year * years), l = std::exp(t.length_rate_per_year * years);
    deck::Crack longer = scaled(t.crack, l, w);
    t.crack = deck::insideDeck(model, longer.marking) ? std::move(longer) : scaled(t.crack, 1.0, w);
  }
  const int fresh = poisson(law.new_cracks_per_year * years, rng);
  for (int n = 0; n < fresh; ++n) {
    config::CrackConfig one = cfg;
    one.count = 1, one.count_max = -1, one.false_count = 0, one.false_count_max = -1;
    for (int attempt = 0; attempt < 20; ++attempt) {
      deck::GroundTruth g;
      try {
        g = deck::placeFeatures(model, one, rng);
      } catch (const core::Error&) {
        continue;
      }
      if (g.cracks.empty() || !apart(g.cracks.front(), s, cfg.min_separation_m)) continue;
      TrueCrack t{s.next_id++, std::move(g.cracks.front()), 0.0, 0.0, s.day};
      t.width_rate_per_year = drawRate(law.width_rate_per_year, law.rate_spread, rng);
      t.length_rate_per_year = drawRate(law.length_rate_per_year, law.rate_spread, rng);
      s.cracks.push_back(std::move(t));
      break;
    }
  }
  return s;
}

DeckState repaired(const DeckState& state, int id) {
  DeckState s = state;
  const auto n = std::erase_if(s.cracks, [id](const TrueCrack& t) { return t.id == id; });
  if (n == 0) throw core::Error("twin", "no crack " + std::to_string(id) + " to repair");
  return s;
}

deck::GroundTruth truthOf(const DeckState& state) {
  deck::GroundTruth g;
  for (const TrueCrack& t : state.cracks) g.cracks.push_back(t.crack);
  g.false_cracks = state.false_cracks;
  return g;
}

}  // namespace shm::twin
