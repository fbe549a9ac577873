#pragma once
// The static deck image of an episode: procedural concrete, lane markings from the lane
// geometry, cracks and false cracks, under a slowly changing illumination, at about the
// camera's GSD (4096 x 3072 grey on the paper deck, 12.6 MB) so a frame is a crop; off-deck
// pixels show the dark ground or water below. Deterministic for a seed.
//
// The raster and the deck mask are made once per deck; an episode only draws its noise lattices
// and lists its painted pixels, and each 128 x 128 px tile is drawn the first time something
// reads it. A reset thus costs milliseconds instead of a whole 12.6 MP image, and the image a
// reader sees is the same, byte for byte, whatever order its tiles were drawn in.

#include "config/deck.hpp"
#include "config/limits.hpp"
#include "core/raster.hpp"
#include "deck/camera.hpp"
#include "deck/deck_model.hpp"
#include "deck/ground_truth.hpp"
#include "deck/paint.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace shm::deck {

inline constexpr double kConcreteGrey = 150.0;  ///< mean grey of weathered concrete, 0-255

/// Texture pixels rows [row0, row1) x columns [col0, col1); parts outside the texture are ignored.
struct PixelBox {
  int row0 = 0;  ///< first row, px
  int col0 = 0;  ///< first column, px
  int row1 = 0;  ///< one past the last row, px
  int col1 = 0;  ///< one past the last column, px
};

class DeckTexture {
public:
  DeckTexture();
  /// The texture of `model` at `resolution` m/px, with no episode begun (all tiles blank until
  /// begin()). Throws core::Error("deck", ...) when it would exceed limits.max_raster_mb, rather
  /// than exhausting memory.
  DeckTexture(const DeckModel& model, double resolution, const config::LimitsConfig& limits = {});
  DeckTexture(DeckTexture&&) noexcept;
  DeckTexture& operator=(DeckTexture&&) noexcept;
  ~DeckTexture();

  /// Starts the image of an episode with these features and seed; tiles are drawn as read.
  void begin(const GroundTruth& truth, std::uint64_t seed);

  /// The raster, with at least the pixels of `box` drawn; row 0 at deck y = 0. Drawing is
  /// not thread-safe: one reader of a texture at a time.
  const core::Raster<std::uint8_t>& grey(const PixelBox& box) const;
  /// The raster, all of it drawn.
  const core::Raster<std::uint8_t>& grey() const;
  /// Same size as the raster: 1 on the deck area.
  const core::Mask& onDeck() const;
  /// The deck under `out` drawn at out.resolution m/px, finer than the raster's (a close-up): row 0
  /// at deck y = origin.y(). The same concrete, paint and light as the raster, the noise lattices and
  /// the paint evaluated at the finer pixel; the grain is drawn per fine pixel; the deck's outline
  /// is the raster's. Throws core::Error("deck", ...) before an episode began the texture.
  void drawPatch(const core::Vec2& origin, core::Raster<std::uint8_t>& out) const;

  int width() const;          ///< px
  int height() const;         ///< px
  double resolution() const;  ///< m/px

private:
  struct Painter;
  std::unique_ptr<Painter> painter_;
};

/// Texture resolution for a run: deck.resolution_m when set, else the camera's GSD (so a
/// frame is a 1:1 crop; 0.195 m on the paper camera), m/px.
double textureResolution(const config::DeckConfig& deck, const Camera& camera);

/// Lane markings from the lane shapes (net coordinates through the deck frame): per edge, a
/// solid line at the outer boundaries and 3 m dashes with 9 m gaps between its lanes.
std::vector<Marking> laneMarkings(const core::BridgeGeometry& geometry);

/// The texture of one episode at `resolution` m/px (DeckTexture, then begin). Throws as the
/// constructor does.
DeckTexture renderDeckTexture(const DeckModel& model, const GroundTruth& truth, double resolution, std::uint64_t seed,
                              const config::LimitsConfig& limits = {});

}  // namespace shm::deck
