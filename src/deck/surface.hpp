#pragma once
// The static deck image of an episode: procedural concrete, lane markings from the lane
// geometry, cracks and false cracks, under a slowly changing illumination. Rendered once per
// episode at about the camera's GSD (4096 x 3072 grey on the paper deck, 12.6 MB) so a frame is
// a crop; off-deck pixels show the dark ground or water below. Deterministic for a seed.

#include "config/deck.hpp"
#include "config/limits.hpp"
#include "core/raster.hpp"
#include "deck/camera.hpp"
#include "deck/deck_model.hpp"
#include "deck/ground_truth.hpp"
#include "deck/paint.hpp"

#include <cstdint>
#include <vector>

namespace shm::deck {

inline constexpr double kConcreteGrey = 150.0;  ///< mean grey of weathered concrete, 0-255

struct DeckTexture {
  core::Raster<std::uint8_t> grey;  ///< deck frame, row 0 at deck y = 0, `grey.resolution` m/px
  core::Mask on_deck;               ///< same size: 1 on the deck area
};

/// Texture resolution for a run: deck.resolution_m when set, else the camera's GSD (so a
/// frame is a 1:1 crop; 0.195 m on the paper camera), m/px.
double textureResolution(const config::DeckConfig& deck, const Camera& camera);

/// Lane markings from the lane shapes (net coordinates through the deck frame): per edge, a
/// solid line at the outer boundaries and 3 m dashes with 9 m gaps between its lanes.
std::vector<Marking> laneMarkings(const core::BridgeGeometry& geometry);

/// Renders the deck at `resolution` m/px. Throws core::Error("deck", ...) when the texture
/// would exceed limits.max_raster_mb, rather than exhausting memory.
DeckTexture renderDeckTexture(const DeckModel& model, const GroundTruth& truth, double resolution, std::uint64_t seed,
                              const config::LimitsConfig& limits = {});

}  // namespace shm::deck
