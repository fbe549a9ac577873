#include "twin/growth.hpp"

#include "core/error.hpp"
#include "deck/deck_model.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace shm;

namespace {

deck::DeckModel squareDeck(double side = 200.0) {
  core::BridgeGeometry g;
  g.length = g.breadth = side;
  g.area = {{core::Vec2(0, 0), core::Vec2(side, 0), core::Vec2(side, side), core::Vec2(0, side)}};
  return deck::buildDeckModel(g, config::DeckConfig{}, 100.0);
}

twin::DeckState start(const deck::DeckModel& model, int cracks, std::uint64_t seed, const twin::GrowthLaw& law = {}) {
  config::CrackConfig cfg;
  cfg.count = cracks;
  core::Rng rng(seed);
  const deck::GroundTruth placed = deck::placeFeatures(model, cfg, rng);
  return twin::initialState(placed, law, rng);
}

}  // namespace

TEST_CASE("a crack grows by exp(k t) in width and length at its own rates", "[twin]") {
  const deck::DeckModel model = squareDeck();
  twin::GrowthLaw law;
  law.new_cracks_per_year = 0.0;
  const twin::DeckState s0 = start(model, 4, 3, law);
  REQUIRE(s0.cracks.size() == 4);
  core::Rng rng(9);
  const twin::DeckState s1 = twin::grown(s0, 365.25, model, config::CrackConfig{}, law, rng);
  REQUIRE(s1.cracks.size() == 4);
  CHECK(s1.day == 365.25);
  for (size_t i = 0; i < s0.cracks.size(); ++i) {
    const twin::TrueCrack& a = s0.cracks[i];
    const twin::TrueCrack& b = s1.cracks[i];
    CHECK(b.id == a.id);
    CHECK(b.crack.width_m == Approx(a.crack.width_m * std::exp(a.width_rate_per_year)));
    // A crack whose longer self leaves the deck keeps its length; here all fit.
    CHECK(b.crack.length_m == Approx(a.crack.length_m * std::exp(a.length_rate_per_year)));
    CHECK(core::length(b.crack.spine.front()) == Approx(core::length(a.crack.spine.front()) * std::exp(a.length_rate_per_year)));
    for (size_t k = 0; k < a.crack.marking.strokes.front().widths.size(); ++k)
      CHECK(b.crack.marking.strokes.front().widths[k] ==
            Approx(a.crack.marking.strokes.front().widths[k] * std::exp(a.width_rate_per_year)));
  }
}

TEST_CASE("per-crack rates spread log-normally around the law's medians", "[twin]") {
  const deck::DeckModel model = squareDeck(400.0);
  twin::GrowthLaw law;
  const twin::DeckState s = start(model, 30, 5, law);
  std::vector<double> logs;
  for (const twin::TrueCrack& c : s.cracks) {
    CHECK(c.width_rate_per_year > 0.0);
    logs.push_back(std::log(c.width_rate_per_year / law.width_rate_per_year));
  }
  double mean = 0;
  for (double l : logs) mean += l / double(logs.size());
  CHECK(std::abs(mean) < 0.25);
  CHECK(s.cracks.front().width_rate_per_year != s.cracks.back().width_rate_per_year);
}

TEST_CASE("new cracks appear at the law's rate, apart from the others, born on their day", "[twin]") {
  const deck::DeckModel model = squareDeck(400.0);
  twin::GrowthLaw law;
  law.new_cracks_per_year = 8.0;
  twin::DeckState s = start(model, 3, 7, law);
  core::Rng rng(11);
  config::CrackConfig cfg;
  int born = 0;
  for (int k = 0; k < 10; ++k) {
    const size_t before = s.cracks.size();
    s = twin::grown(s, 90.0, model, cfg, law, rng);
    for (size_t i = before; i < s.cracks.size(); ++i) {
      CHECK(s.cracks[i].born_day == s.day);
      CHECK(s.cracks[i].id == int(i));
      CHECK(deck::insideDeck(model, s.cracks[i].crack.marking));
    }
    born += int(s.cracks.size() - before);
  }
  // 8 a year over 900 days: about 20 (Poisson).
  CHECK(born >= 8);
  CHECK(born <= 34);
  CHECK(s.next_id == int(s.cracks.size()));
}

TEST_CASE("the same seed grows the same deck; a repaired crack is gone", "[twin]") {
  const deck::DeckModel model = squareDeck();
  const twin::DeckState s0 = start(model, 3, 2);
  core::Rng a(4), b(4);
  const twin::DeckState x = twin::grown(s0, 90, model, {}, {}, a), y = twin::grown(s0, 90, model, {}, {}, b);
  REQUIRE(x.cracks.size() == y.cracks.size());
  for (size_t i = 0; i < x.cracks.size(); ++i) CHECK(x.cracks[i].crack.width_m == y.cracks[i].crack.width_m);
  const twin::DeckState r = twin::repaired(x, 1);
  CHECK(r.cracks.size() == x.cracks.size() - 1);
  for (const twin::TrueCrack& c : r.cracks) CHECK(c.id != 1);
  CHECK(twin::truthOf(r).cracks.size() == r.cracks.size());
  CHECK_THROWS_AS(twin::repaired(r, 1), core::Error);
}

TEST_CASE("a negative growth rate is refused naming the field", "[twin]") {
  twin::GrowthLaw law;
  law.width_rate_per_year = -0.1;
  CHECK_THROWS_WITH(twin::validate(law), Catch::Contains("twin.width_rate_per_year"));
}
