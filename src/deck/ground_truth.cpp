#include "deck/ground_truth.hpp"

#include "core/error.hpp"

#include <array>
#include <cmath>
#include <optional>

namespace shm::deck {

using core::Vec2;

namespace {

// Rejection sampling, per feature: kSizes length ranges (the configured one, then shorter ones),
// kShapes fresh shapes per range and kPoses random positions and angles per shape.
constexpr int kSizes = 5;
constexpr int kShapes = 8;
constexpr int kPoses = 100;
constexpr int kTries = kSizes * kShapes * kPoses;
constexpr double kJointMarginM = 0.3;  // an expansion joint stops this short of the deck's edges
constexpr double kScanStepM = 0.2;     // step of the scan for the deck's extent across a point
constexpr double kPaintReachM = 2.0;   // painted extent beyond the outline points (round stroke ends), at most

// The length range shrunk towards its minimum: size 0 is the configured range, the last size the
// minimum length alone. Lengths stay within [min_length_m, max_length_m].
config::CrackConfig shrunk(const config::CrackConfig& cfg, int size) {
  config::CrackConfig c = cfg;
  const double f = 1.0 - double(size) / (kSizes - 1);
  c.max_length_m = cfg.min_length_m + (cfg.max_length_m - cfg.min_length_m) * f;
  return c;
}

struct Placed {
  const Marking* marking;
  std::array<Vec2, 2> box;  // bounds of its outline points
};

std::array<Vec2, 2> boxOf(const Marking& m) { return core::bounds(outlinePoints(m)); }

// On the deck area and at least `separation` from every placed marking.
bool fits(const DeckModel& model, const Marking& m, double separation, const std::vector<Placed>& others) {
  if (!insideDeck(model, m)) return false;
  const auto box = boxOf(m);
  const double gap = separation + kPaintReachM;
  for (const Placed& o : others) {
    // Bounding boxes far apart cannot be too close: skip the segment-by-segment clearance.
    if (box[0].x() - o.box[1].x() > gap || o.box[0].x() - box[1].x() > gap || box[0].y() - o.box[1].y() > gap ||
        o.box[0].y() - box[1].y() > gap)
      continue;
    if (clearance(m, *o.marking) < separation) return false;
  }
  return true;
}

// A uniformly random point of the deck area (rejection over the deck's extent).
std::optional<Vec2> deckPoint(const DeckModel& model, core::Rng& rng) {
  for (int k = 0; k < 1000; ++k) {
    const Vec2 p(rng.uniform(0.0, model.length()), rng.uniform(0.0, model.breadth()));
    if (model.onDeck(p)) return p;
  }
  return std::nullopt;
}

bool alongDeck(const Crack&) { return false; }
bool alongDeck(const FalseCrack& f) { return f.along_deck; }

// `local` placed with the centre of its painted extent on random deck points, at random angles
// (along the deck axes for joints, skid marks and worn markings), until it fits.
template <typename Feature>
std::optional<Feature> pose(const DeckModel& model, const Feature& local, double separation,
                            const std::vector<Placed>& others, core::Rng& rng) {
  const bool along = alongDeck(local);
  const auto box = boxOf(local.marking);
  const Vec2 mid = 0.5 * (box[0] + box[1]);
  for (int t = 0; t < kPoses; ++t) {
    const double angle = along ? (rng.bernoulli(0.5) ? 0.0 : M_PI) + rng.uniform(-0.05, 0.05) : rng.uniform(0.0, 2 * M_PI);
    const std::optional<Vec2> at = deckPoint(model, rng);
    if (!at) return std::nullopt;
    Feature f = placed(local, *at - rotate(mid, angle), angle);
    if (fits(model, f.marking, separation, others)) return f;
  }
  return std::nullopt;
}

// Shapes from `make(cfg, rng)`, longest range first, posed until one fits.
template <typename Feature, typename Make>
std::optional<Feature> placeShrinking(const DeckModel& model, const config::CrackConfig& cfg,
                                      const std::vector<Placed>& others, core::Rng& rng, Make&& make) {
  for (int size = 0; size < kSizes; ++size) {
    const config::CrackConfig c = shrunk(cfg, size);
    for (int s = 0; s < kShapes; ++s)
      if (auto f = pose(model, make(c, rng), cfg.min_separation_m, others, rng)) return f;
  }
  return std::nullopt;
}

// An expansion joint runs across the deck (deck y) and cannot be longer than the deck is wide
// where it lies: on a deck of separate carriageway strips it spans (part of) one strip. Its
// drawn length is cut to the deck's extent across the chosen point, less a margin at each edge.
std::optional<FalseCrack> placeJoint(const DeckModel& model, const config::CrackConfig& cfg,
                                     const std::vector<Placed>& others, core::Rng& rng) {
  for (int size = 0; size < kSizes; ++size) {
    const config::CrackConfig c = shrunk(cfg, size);
    for (int t = 0; t < kShapes * kPoses; ++t) {
      const std::optional<Vec2> p = deckPoint(model, rng);
      if (!p) return std::nullopt;
      const double want = rng.uniform(c.min_length_m, c.max_length_m);
      const auto reach = [&](double dir) {
        double d = 0.0;
        while (d < want && model.onDeck(*p + Vec2(0.0, dir * (d + kScanStepM)))) d += kScanStepM;
        return d;
      };
      const double below = reach(-1.0), above = reach(1.0);
      const double len = std::min(want, below + above - 2.0 * kJointMarginM);
      if (!(len > 0.0) || len < std::min(cfg.min_length_m, want)) continue;
      const double y = rng.uniform(p->y() - below + kJointMarginM + 0.5 * len, p->y() + above - kJointMarginM - 0.5 * len);
      const double angle = (rng.bernoulli(0.5) ? 0.0 : M_PI) + rng.uniform(-0.05, 0.05);
      FalseCrack f = placed(makeExpansionJoint(len), Vec2(p->x(), y), angle);
      if (fits(model, f.marking, cfg.min_separation_m, others)) return f;
    }
  }
  return std::nullopt;
}

std::optional<FalseCrack> placeFalse(const DeckModel& model, FalseKind kind, const config::CrackConfig& cfg,
                                     const std::vector<Placed>& others, core::Rng& rng) {
  if (kind == FalseKind::ExpansionJoint) return placeJoint(model, cfg, others, rng);
  return placeShrinking<FalseCrack>(model, cfg, others, rng, [kind](const config::CrackConfig& c, core::Rng& r) {
    return makeFalseCrack(kind, c, r);
  });
}

[[noreturn]] void noRoom(const std::string& what) {
  throw core::Error("deck", "no room for " + what + " after " + std::to_string(kTries) +
                                " tries; lower cracks.count, cracks.false_count or cracks.min_separation_m");
}

}  // namespace

bool insideDeck(const DeckModel& model, const Marking& m) {
  for (const core::Vec2& p : outlinePoints(m))
    if (!model.onDeck(p)) return false;
  return true;
}

GroundTruth placeFeatures(const DeckModel& model, const config::CrackConfig& drawn, core::Rng& rng) {
  config::CrackConfig cfg = drawn;
  // Ranges draw first and only when set, so a fixed count keeps the stream of every other draw.
  if (cfg.count_max > cfg.count) cfg.count += int(rng.index(size_t(cfg.count_max - cfg.count + 1)));
  if (cfg.false_count_max > cfg.false_count)
    cfg.false_count += int(rng.index(size_t(cfg.false_count_max - cfg.false_count + 1)));
  GroundTruth t;
  std::vector<Placed> others;
  t.cracks.reserve(cfg.count);
  t.false_cracks.reserve(cfg.false_count);
  for (int i = 0; i < cfg.count; ++i) {
    const CrackKind kind = drawCrackKind(rng);
    std::optional<Crack> c = placeShrinking<Crack>(model, cfg, others, rng,
                                                   [kind](const config::CrackConfig& k, core::Rng& r) { return makeCrack(kind, k, r); });
    if (!c) noRoom("crack " + std::to_string(i + 1) + " (" + toString(kind) + ")");
    t.cracks.push_back(std::move(*c));
    others.push_back({&t.cracks.back().marking, boxOf(t.cracks.back().marking)});
  }
  const int first = int(rng.index(kFalseKindCount));
  for (int i = 0; i < cfg.false_count; ++i) {
    const FalseKind wanted = FalseKind((first + i) % kFalseKindCount);
    std::optional<FalseCrack> f;
    // A kind with no room even at its shortest gives way to the next kinds of the cycle.
    for (int k = 0; k < kFalseKindCount && !f; ++k)
      f = placeFalse(model, FalseKind((first + i + k) % kFalseKindCount), cfg, others, rng);
    if (!f) noRoom("false crack " + std::to_string(i + 1) + " (" + toString(wanted) + " or any other kind)");
    t.false_cracks.push_back(std::move(*f));
    others.push_back({&t.false_cracks.back().marking, boxOf(t.false_cracks.back().marking)});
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
