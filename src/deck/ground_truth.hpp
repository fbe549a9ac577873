#pragma once
// What is really on the deck this episode: the real cracks and the false cracks, placed at
// random inside the deck area and apart from each other. Fixed for the episode.

#include "config/deck.hpp"
#include "core/raster.hpp"
#include "core/rng.hpp"
#include "deck/crack.hpp"
#include "deck/deck_model.hpp"
#include "deck/false_crack.hpp"

#include <vector>

namespace shm::deck {

struct GroundTruth {
  std::vector<Crack> cracks;             ///< deck coordinates
  std::vector<FalseCrack> false_cracks;  ///< deck coordinates
};

/// Pixel values of groundTruthMask.
inline constexpr std::uint8_t kMaskCrack = 1;
inline constexpr std::uint8_t kMaskFalse = 2;

/// Places cfg.count cracks (kinds at random) and cfg.false_count false cracks (kinds cycling
/// through all seven from a random start, so N of them show min(N, 7) different kinds) at
/// random positions and angles, each wholly on the deck area and at least
/// cfg.min_separation_m from every other. Joints, skid marks and worn markings keep to the deck
/// axes. Throws core::Error("deck", ...) when a feature finds no room after many tries.
GroundTruth placeFeatures(const DeckModel& model, const config::CrackConfig& cfg, core::Rng& rng);

/// The ground truth rasterised over the deck frame (w x h at `resolution`): kMaskCrack where a
/// real crack is painted, else kMaskFalse where a false crack is, else 0.
core::Mask groundTruthMask(const GroundTruth& truth, int width, int height, double resolution);

/// True when every outline point of `m` is on the deck area.
bool insideDeck(const DeckModel& model, const Marking& m);

}  // namespace shm::deck
