#pragma once
// What a detector reports: regions in deck coordinates with a confidence and the image crop
// they came from. The reward uses these (a UAV cannot know the truth); matching.hpp labels them
// against the ground truth for the metrics.

#include "core/geometry.hpp"
#include "deck/image.hpp"
#include "deck/renderer.hpp"

namespace shm::detect {

/// Where a frame lies on the deck: pixel (row, col)'s centre is at
/// origin + ((col + 0.5) m_per_px, (row + 0.5) m_per_px), as for deck::Frame.
struct FrameGeometry {
  core::Vec2 origin = core::Vec2::Zero();  ///< deck coordinates of the image's (0, 0) corner, m
  double m_per_px = 1.0;                   ///< ground sample distance, m per pixel

  /// The geometry of a rendered camera frame.
  static FrameGeometry of(const deck::Frame& f) { return {f.origin, f.gsd_m}; }
  /// Deck coordinates of a (fractional) pixel position, centre convention.
  core::Vec2 toDeck(double row, double col) const {
    return origin + core::Vec2((col + 0.5) * m_per_px, (row + 0.5) * m_per_px);
  }
};

struct Detection {
  core::OrientedBox region;     ///< deck coordinates: centre, extent along/across the main axis, m
  core::Polyline axis;          ///< main axis end to end through the region, deck coordinates, m
  double confidence = 0.0;      ///< detector score in [0, 1]
  int area_px = 0;              ///< frame pixels the region covers
  double length_m = 0.0;        ///< the crack's length measured from the frame, m (measure.hpp)
  double width_m = 0.0;         ///< the crack's width measured from the frame, m (measure.hpp)
  double m_per_px = 0.0;        ///< ground sample distance of the image it was found in (a frame or a close-up), m
  deck::Image crop;             ///< the frame around the region (a few pixels of margin)
};

/// A detector's yes/no answer for a whole image (a close-up used as a classifier input).
struct Verdict {
  bool crack = false;
  double confidence = 0.0;  ///< Canny: best edge evaluation score; CNN: crack probability
};

}  // namespace shm::detect
