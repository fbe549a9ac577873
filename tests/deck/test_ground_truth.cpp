#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "deck/ground_truth.hpp"
#include "fixture.hpp"

#include <cmath>
#include <set>

using namespace shm;
using namespace shm::deck;

namespace {

DeckModel smallDeck(double length, double breadth) {
  config::DeckConfig cfg;
  cfg.cell_size_m = 20.0;
  return buildDeckModel(test::rectangleDeck(length, breadth), cfg, 20.0);
}

// The shipped bridge's layout: six two-way carriageways of 16 m (four 3.5 m lanes and a 1 m
// shoulder each side) spread over a 600 m breadth, 800 m long; the area is the lanes' pieces,
// overlapping, as traffic/ builds it from the net.
DeckModel stripDeck() {
  core::BridgeGeometry g;
  g.length = 800;
  g.breadth = 600;
  for (int s = 0; s < 6; ++s)
    for (int k = 0; k < 4; ++k) {
      const double y = 116.8 * s + 2.75 + 3.5 * k;
      g.lanes.push_back({"e" + std::to_string(s) + "_" + std::to_string(k), "e" + std::to_string(s),
                         {core::Vec2(0, y), core::Vec2(800, y)}, 3.5});
      g.area.push_back({core::Vec2(0, y - 2.75), core::Vec2(800, y - 2.75), core::Vec2(800, y + 2.75), core::Vec2(0, y + 2.75)});
    }
  config::DeckConfig cfg;
  cfg.coverage_resolution_m = 1.0;
  return buildDeckModel(g, cfg, 100.0);
}

// Which strip a deck y lies in, -1 between strips.
int stripOf(double y) {
  const int s = int(std::floor(y / 116.8));
  return y - 116.8 * s <= 16.0 ? s : -1;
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

TEST_CASE("count ranges draw each deck's counts; without them the draws are as before", "[deck]") {
  const DeckModel m = smallDeck(200, 120);
  config::CrackConfig fixed;
  fixed.count = 3;
  fixed.false_count = 1;
  config::CrackConfig ranged = fixed;
  ranged.count_max = 6;
  ranged.false_count_max = 4;
  std::set<size_t> counts, falses;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    core::Rng rng(seed);
    const GroundTruth t = placeFeatures(m, ranged, rng);
    CHECK(t.cracks.size() >= 3);
    CHECK(t.cracks.size() <= 6);
    CHECK(t.false_cracks.size() >= 1);
    CHECK(t.false_cracks.size() <= 4);
    counts.insert(t.cracks.size());
    falses.insert(t.false_cracks.size());
  }
  CHECK(counts.size() == 4);  // every count of the range occurs in 40 decks
  CHECK(falses.size() == 4);
  // A maximum at or below the count is no range: the same deck as the fixed settings.
  config::CrackConfig same = fixed;
  same.count_max = 3;
  core::Rng a(7), b(7);
  const GroundTruth ta = placeFeatures(m, fixed, a), tb = placeFeatures(m, same, b);
  REQUIRE(ta.cracks.size() == tb.cracks.size());
  for (size_t i = 0; i < ta.cracks.size(); ++i) CHECK(outlinePoints(ta.cracks[i].marking) == outlinePoints(tb.cracks[i].marking));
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

TEST_CASE("10 cracks and 5 false cracks fit the shipped strip deck for every seed", "[deck]") {
  const DeckModel m = stripDeck();
  config::CrackConfig cfg;  // paper limits: up to 20 m long, 5 m apart
  cfg.count = 10;
  cfg.false_count = 5;
  int joints = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    INFO("seed " << seed);
    core::Rng rng(seed);
    GroundTruth t;
    REQUIRE_NOTHROW(t = placeFeatures(m, cfg, rng));
    REQUIRE(t.cracks.size() == 10);
    REQUIRE(t.false_cracks.size() == 5);
    std::vector<const Marking*> all;
    for (const Crack& c : t.cracks) {
      CHECK(c.length_m <= cfg.max_length_m + 1e-6);
      all.push_back(&c.marking);
    }
    for (const FalseCrack& f : t.false_cracks) {
      all.push_back(&f.marking);
      if (f.kind != FalseKind::ExpansionJoint) continue;
      // Across one strip, no longer than it is wide.
      ++joints;
      const core::Polyline& l = f.lines.at(0);
      CHECK(std::abs(l.back().y() - l.front().y()) <= 16.0);
      CHECK(stripOf(l.front().y()) == stripOf(l.back().y()));
      CHECK(core::length(l) >= cfg.min_length_m - 1e-6);
    }
    for (const Marking* a : all)
      for (const core::Vec2& p : outlinePoints(*a)) {
        CHECK(m.onDeck(p));
        CHECK(stripOf(p.y()) >= 0);
      }
    for (size_t i = 0; i < all.size(); ++i)
      for (size_t j = i + 1; j < all.size(); ++j) CHECK(clearance(*all[i], *all[j]) >= cfg.min_separation_m);
  }
  CHECK(joints >= 50);  // five false cracks cycling through seven kinds include a joint most times
}

TEST_CASE("a false-crack kind with no room gives way to one that fits", "[deck]") {
  // A 2.4 m wide strip: an expansion joint (at least 2 m, 0.3 m short of each edge) cannot lie
  // across it, so the joint's turn goes to the next kind.
  core::BridgeGeometry g = test::rectangleDeck(100, 60);
  g.area = {{core::Vec2(0, 30), core::Vec2(100, 30), core::Vec2(100, 32.4), core::Vec2(0, 32.4)}};
  config::DeckConfig dc;
  dc.cell_size_m = 20;
  const DeckModel m = buildDeckModel(g, dc, 20);
  config::CrackConfig cfg;
  cfg.count = 0;
  cfg.false_count = 7;
  cfg.max_length_m = 6;
  cfg.min_separation_m = 1;
  core::Rng rng(3);
  const GroundTruth t = placeFeatures(m, cfg, rng);
  REQUIRE(t.false_cracks.size() == 7);
  for (const FalseCrack& f : t.false_cracks) {
    CHECK(f.kind != FalseKind::ExpansionJoint);
    for (const core::Vec2& p : outlinePoints(f.marking)) CHECK(m.onDeck(p));
  }
}
