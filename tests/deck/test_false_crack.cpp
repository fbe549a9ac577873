#include <catch2/catch.hpp>

#include "deck/false_crack.hpp"

#include <set>

using namespace shm;
using namespace shm::deck;

TEST_CASE("every false crack kind has labelled geometry and paint", "[deck]") {
  const config::CrackConfig cfg;
  core::Rng rng(9);
  std::set<std::string> labels;
  for (int k = 0; k < kFalseKindCount; ++k) {
    const FalseCrack f = makeFalseCrack(FalseKind(k), cfg, rng);
    INFO(toString(f.kind));
    CHECK(f.kind == FalseKind(k));
    CHECK_FALSE(f.lines.empty());
    CHECK(f.marking.strokes.size() + f.marking.fills.size() > 0);
    labels.insert(toString(f.kind));
    // Size follows the crack limits: nothing reaches beyond the max length (plus a skid mark's
    // track width) from the local origin's neighbourhood.
    const auto [lo, hi] = core::bounds(outlinePoints(f.marking));
    CHECK((hi - lo).norm() <= cfg.max_length_m * 1.5 + 2.0);
  }
  CHECK(labels.size() == 7);
  CHECK(labels.count("expansion_joint") == 1);
}

TEST_CASE("false cracks differ from real cracks in how they are painted", "[deck]") {
  const config::CrackConfig cfg;
  core::Rng rng(2);
  // Sealed cracks are smooth: a constant width, unlike the real crack's taper and jags.
  const FalseCrack sealed = makeFalseCrack(FalseKind::SealedCrack, cfg, rng);
  for (const Stroke& s : sealed.marking.strokes)
    for (double w : s.widths) CHECK(w == s.widths.front());
  // Worn markings are bright paint, skid marks and stains soft and dark.
  const FalseCrack worn = makeFalseCrack(FalseKind::WornMarking, cfg, rng);
  for (const Stroke& s : worn.marking.strokes) CHECK(s.tone > 200);
  const FalseCrack skid = makeFalseCrack(FalseKind::SkidMark, cfg, rng);
  REQUIRE(skid.marking.strokes.size() == 2);
  CHECK(skid.marking.strokes[0].alpha < 0.6);
  CHECK(skid.along_deck);
  const FalseCrack placedStain = placed(makeFalseCrack(FalseKind::Stain, cfg, rng), core::Vec2(50, 40), 0.3);
  REQUIRE(placedStain.marking.fills.size() == 1);
  CHECK(core::contains(placedStain.marking.fills[0].outline, core::Vec2(50, 40)));
}
