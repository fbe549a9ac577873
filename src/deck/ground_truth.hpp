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

/// Places cfg.count cracks (kinds at random) and cfg.false_count false cracks (each a count drawn
/// from [count, count_max] / [false_count, false_count_max] where those are set; kinds cycling
/// through all seven from a random start, so N of them show min(N, 7) different kinds) at
/// random positions and angles, each wholly on the deck area and at least
/// cfg.min_separation_m from every other. Joints, skid marks and worn markings keep to the deck
/// axes. Narrow decks (e.g. separate carriageway strips):
/// - a feature is centred on a random deck point, so a long one fits a strip along its length;
/// - a feature that finds no room at its drawn size is drawn again from shorter length ranges,
///   down to cracks.min_length_m (lengths always stay within the configured range);
/// - an expansion joint runs across the deck (deck y) and is cut to the deck's width where it
///   lies, less 0.3 m at each edge: on a strip deck it spans (part of) one strip;
/// - a false-crack kind with no room even at its shortest gives way to the next kind of the
///   cycle (so the count is kept, the mix of kinds may differ).
/// Throws core::Error("deck", ...) when a feature (any kind, for false cracks) finds no room.
GroundTruth placeFeatures(const DeckModel& model, const config::CrackConfig& cfg, core::Rng& rng);

/// The ground truth rasterised over the deck frame (w x h at `resolution`): kMaskCrack where a
/// real crack is painted, else kMaskFalse where a false crack is, else 0.
core::Mask groundTruthMask(const GroundTruth& truth, int width, int height, double resolution);

/// True when every outline point of `m` is on the deck area.
bool insideDeck(const DeckModel& model, const Marking& m);

}  // namespace shm::deck
