#pragma once
// Camera frames: the deck under the footprint at this moment. The static deck texture is
// cropped (nearest texture pixel per frame pixel: a 1:1 copy when the texture is at the GSD),
// then the vehicles present are drawn, then motion blur and sensor noise. Per-frame work is only
// the crop, the vehicles and the noise, so a 512 x 512 frame takes well under a millisecond.

#include "config/deck.hpp"
#include "core/raster.hpp"
#include "core/rng.hpp"
#include "deck/camera.hpp"
#include "deck/image.hpp"
#include "deck/surface.hpp"
#include "deck/vehicle.hpp"

#include <vector>

namespace shm::deck {

struct Frame {
  Image image;             ///< grey, frame_px x frame_px; row 0 at the footprint's low-y side
  core::Mask occlusion;    ///< same size, 1 where a vehicle body hides the deck; resolution = GSD
  core::Vec2 origin;       ///< deck coordinates of the image's (0, 0) corner, m
  double gsd_m = 0.0;      ///< m per pixel

  /// Deck coordinates of pixel (row, col)'s centre.
  core::Vec2 toDeck(double row, double col) const { return origin + core::Vec2((col + 0.5) * gsd_m, (row + 0.5) * gsd_m); }
};

/// Grey level of anything outside the texture (beyond the deck's extent).
inline constexpr std::uint8_t kOutsideGrey = 50;

/// Zero-mean Gaussian sensor noise of `sigma` grey levels. Drawing a normal per pixel costs
/// more than the rest of a frame, so a pool of samples is drawn once and each frame row adds a
/// run of it from a random start: rows are independent across frames and within one.
class SensorNoise {
public:
  /// A pool for rows up to `max_row` values long.
  SensorNoise(double sigma, int max_row);
  /// Adds noise to every row of `image` (row length <= max_row), the starts drawn from `seed`.
  void apply(Image& image, std::uint64_t seed) const;

private:
  std::vector<std::int8_t> pool_;
  int max_row_;
};

class FrameRenderer {
public:
  /// Keeps references to the texture (which must outlive the renderer) and the camera.
  FrameRenderer(const DeckTexture& texture, const Camera& camera, const config::CameraConfig& cfg);

  /// Renders the frame with the UAV over `centre` (deck coordinates). `motion` is the flight
  /// direction (deck coordinates, any length; zero = hovering), which the blur follows along its
  /// dominant axis. Noise draws from `rng`. `out` is reused between calls to avoid allocation.
  void render(const core::Vec2& centre, const std::vector<VehicleView>& vehicles, const core::Vec2& motion,
              core::Rng& rng, Frame& out) const;

  /// Renders a close-up: the deck square of `side_px` pixels at `gsd_m` (finer than the texture)
  /// from `origin` (deck coordinates of its (0, 0) corner), drawn anew from the deck's features
  /// (DeckTexture::drawPatch), the vehicles present on it and sensor noise from `rng`; no motion
  /// blur, the camera hovers. side_px is at most the camera's frame_px.
  void renderCloseUp(const core::Vec2& origin, int side_px, double gsd_m, const std::vector<VehicleView>& vehicles,
                     core::Rng& rng, Frame& out) const;

  const Camera& camera() const { return camera_; }

private:
  const DeckTexture& texture_;
  Camera camera_;
  double blur_px_;
  SensorNoise noise_;
  bool noisy_;
};

/// Box blur of `length` pixels along rows (horizontal) or columns, in place.
void motionBlur(Image& image, double length, bool horizontal);

}  // namespace shm::deck
