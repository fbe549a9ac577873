#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "deck/ground_truth.hpp"
#include "fixture.hpp"

#include <set>

using namespace shm;
using namespace shm::deck;

namespace {

DeckModel smallDeck(double length, double breadth) {
  config::DeckConfig cfg;
  cfg.cell_size_m = 20.0;
  return buildDeckModel(test::rectangleDeck(length, breadth), cfg, 20.0);
}

}  // namespace

TEST_CASE("placed cracks and false cracks are on the deck and apart", "[deck]") {
  const DeckModel m = smallDeck(200, 120);
  config::CrackConfig cfg;
  cfg.count = 10;
  cfg.false_count = 7;
  core::Rng rng(21);
  const GroundTruth t = placeFeatures(m, cfg, rng);
  REQUIRE(t.cracks.size() == 10);
  REQUIRE(t.false_cracks.size() == 7);
  std::vector<const Marking*> all;
  for (const Crack& c : t.cracks) all.push_back(&c.marking);
  for (const FalseCrack& f : t.false_cracks) all.push_back(&f.marking);
  for (const Marking* a : all) {
    for (const core::Vec2& p : outlinePoints(*a)) {
      CHECK(p.x() >= 0.0);
      CHECK(p.x() <= 200.0);
      CHECK(p.y() >= 0.0);
      CHECK(p.y() <= 120.0);
    }
  }
  for (size_t i = 0; i < all.size(); ++i)
    for (size_t j = i + 1; j < all.size(); ++j) CHECK(clearance(*all[i], *all[j]) >= cfg.min_separation_m);
  std::set<FalseKind> kinds;
  for (const FalseCrack& f : t.false_cracks) kinds.insert(f.kind);
  CHECK(kinds.size() == 7);  // seven false cracks cycle through every kind
}

TEST_CASE("placement keeps to an irregular deck area", "[deck]") {
  // A narrow 12 m deck strip along the middle of a 100 x 60 m frame.
  core::BridgeGeometry g = test::rectangleDeck(100, 60);
  g.area = {{core::Vec2(0, 24), core::Vec2(100, 24), core::Vec2(100, 36), core::Vec2(0, 36)}};
  config::DeckConfig dc;
  dc.cell_size_m = 20;
  const DeckModel m = buildDeckModel(g, dc, 20);
  config::CrackConfig cfg;
  cfg.count = 3;
  cfg.max_length_m = 8;
  core::Rng rng(4);
  const GroundTruth t = placeFeatures(m, cfg, rng);
  for (const Crack& c : t.cracks)
    for (const core::Vec2& p : outlinePoints(c.marking)) CHECK(m.onDeck(p));
}

TEST_CASE("a deck too small for the cracks is reported", "[deck]") {
  const DeckModel m = smallDeck(20, 20);
  config::CrackConfig cfg;
  cfg.count = 30;
  cfg.min_length_m = 15;
  core::Rng rng(1);
  CHECK_THROWS_AS(placeFeatures(m, cfg, rng), core::Error);
}

TEST_CASE("ground-truth mask marks cracks and false cracks apart", "[deck]") {
  GroundTruth t;
  Crack c;
  c.spine = {{core::Vec2(2, 5), core::Vec2(8, 5)}};
  c.marking.strokes = {Stroke{c.spine[0], {0.6, 0.6}, 30, 0.9}};
  t.cracks.push_back(c);
  FalseCrack f;
  f.marking.fills = {Fill{{core::Vec2(12, 2), core::Vec2(16, 2), core::Vec2(16, 6), core::Vec2(12, 6)}, 70, 0.4}};
  t.false_cracks.push_back(f);
  const core::Mask m = groundTruthMask(t, 40, 20, 0.5);
  CHECK(m.at(10, 10) == kMaskCrack);  // (5.25, 5.25)
  CHECK(m.at(8, 10) == 0);            // (5.25, 4.25): outside the 0.6 m crack
  CHECK(m.at(8, 28) == kMaskFalse);   // (14.25, 4.25)
  CHECK(core::countSet(m) == 12 * 2 + 8 * 8);
}
