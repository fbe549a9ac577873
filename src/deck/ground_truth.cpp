#include "deck/ground_truth.hpp"

#include "core/error.hpp"

#include <cmath>

namespace shm::deck {

namespace {

constexpr int kTries = 4000;  // rejection-sampling attempts per feature before giving up

// Draws a placement for `local` until it is on the deck and clear of `placed`.
template <typename Feature, typename PlaceFn>
Feature place(const DeckModel& model, const Feature& local, bool alongDeck, double separation,
              const std::vector<const Marking*>& others, core::Rng& rng, PlaceFn&& placeFn, const std::string& what) {
  for (int t = 0; t < kTries; ++t) {
    const double angle = alongDeck ? (rng.bernoulli(0.5) ? 0.0 : M_PI) + rng.uniform(-0.05, 0.05) : rng.uniform(0.0, 2 * M_PI);
    const core::Vec2 at(rng.uniform(0.0, model.length()), rng.uniform(0.0, model.breadth()));
    Feature f = placeFn(local, at, angle);
    if (!insideDeck(model, f.marking)) continue;
    bool clear = true;
    for (const Marking* o : others)
      if (clearance(f.marking, *o) < separation) {
        clear = false;
        break;
      }
    if (clear) return f;
  }
  throw core::Error("deck", "no room for " + what + " after " + std::to_string(kTries) +
                                " tries; lower cracks.count, cracks.false_count or cracks.min_separation_m");
}

}  // namespace

bool insideDeck(const DeckModel& model, const Marking& m) {
  for (const core::Vec2& p : outlinePoints(m))
    if (!model.onDeck(p)) return false;
  return true;
}

GroundTruth placeFeatures(const DeckModel& model, const config::CrackConfig& cfg, core::Rng& rng) {
  GroundTruth t;
  std::vector<const Marking*> others;
  t.cracks.reserve(cfg.count);
  t.false_cracks.reserve(cfg.false_count);
  for (int i = 0; i < cfg.count; ++i) {
    const Crack local = makeCrack(drawCrackKind(rng), cfg, rng);
    t.cracks.push_back(place(model, local, false, cfg.min_separation_m, others, rng,
                             [](const Crack& c, const core::Vec2& at, double a) { return placed(c, at, a); },
                             "crack " + std::to_string(i + 1)));
    others.push_back(&t.cracks.back().marking);
  }
  const int first = int(rng.index(kFalseKindCount));
  for (int i = 0; i < cfg.false_count; ++i) {
    const FalseCrack local = makeFalseCrack(FalseKind((first + i) % kFalseKindCount), cfg, rng);
    t.false_cracks.push_back(place(model, local, local.along_deck, cfg.min_separation_m, others, rng,
                                   [](const FalseCrack& f, const core::Vec2& at, double a) { return placed(f, at, a); },
                                   "false crack " + std::to_string(i + 1) + " (" + toString(local.kind) + ")"));
    others.push_back(&t.false_cracks.back().marking);
  }
  return t;
}

core::Mask groundTruthMask(const GroundTruth& truth, int width, int height, double resolution) {
  core::Mask m(width, height, resolution);
  for (const FalseCrack& f : truth.false_cracks) markPixels(m, f.marking, kMaskFalse);
  for (const Crack& c : truth.cracks) markPixels(m, c.marking, kMaskCrack);
  return m;
}

}  // namespace shm::deck
