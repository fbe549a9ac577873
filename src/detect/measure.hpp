#pragma once
// A detection's size on the deck, measured from the frame it was found in (metres), so that a
// crack's growth can be followed from one survey to the next (twin/). Both detectors report it.
//
// The crack's pixels are those inside the detection's region (a pixel of slack) darker than half
// way between the surface and the crack's core (full width at half maximum, the usual way to
// measure a line's width in an image): surface = the median grey of the region's bounds grown by a
// margin, core = their 2nd percentile. Then
// - length: the dark pixels' extent along their principal axis (a chord: a curved crack measures
//   shorter than its arc);
// - width: the dark pixels are cut into slices 4 px long along that axis; a slice's width is the
//   pixel count of its widest cluster across the axis over the slice's length (area per unit
//   length, so a diagonal crack is not widened; clusters, so a fork's branch beside the stem is
//   not added to it); the
//   crack's width is the mean of its widest fifth of slices, as the truth's width is its widest
//   point.
// The resolution is the frame's pixel: a crack under ~2 px wide has no dark core to measure and
// reads as about 1-2 px whatever its true width.
//
// A detector's region can hold several cracks (the CNN's tiles are 12.5 m at the survey's GSD, and
// 4-connected tiles merge): crackPieces() finds the separate cracks in it, so that each is reported
// on its own instead of one report standing for two and the second deduplicated against it.

#include "core/raster.hpp"
#include "deck/image.hpp"
#include "deck/surface.hpp"
#include "detect/detection.hpp"

#include <vector>

namespace shm::detect {

struct CrackSize {
  double length_m = 0.0;  ///< along the principal axis, m
  double width_m = 0.0;   ///< mean of the widest fifth of the slices' widths, m
};

/// The size of the crack inside `region` (deck coordinates) of `frame` (geometry `where`); pixels
/// under a non-zero `occlusion` (frame-sized, optional) are left out. A region with no dark core
/// (less than 16 grey levels below its surface) gets the region's own extents.
CrackSize measureCrack(const deck::Image& frame, const core::Mask* occlusion, const FrameGeometry& where,
                       const core::OrientedBox& region);

/// The separate cracks in `area` (boxes of frame pixels, such as a detector's tiles): the pixels
/// whose black-hat (window kLineWindowM) of the frame smoothed by kSmoothPx, with lane paint clipped
/// to the surface's median grey, is at least kPieceContrast; their 8-connected pieces that are thin
/// and elongated (a crack, not a stain); pieces closer than `join_m` joined into one crack, kept when
/// at least kMinPieceM long and kPeakContrast deep somewhere. Each crack is the box round its pixels
/// along their principal axis (deck coordinates, a pixel of margin), longest first. Pixels under a
/// non-zero `occlusion` (frame-sized, optional) are left out.
std::vector<core::OrientedBox> crackPieces(const deck::Image& frame, const core::Mask* occlusion, const FrameGeometry& where,
                                           const std::vector<deck::PixelBox>& area, double join_m);

// Smoothing averages the concrete's pixel-sized grain away while a crack, long along its axis, keeps
// most of its contrast: at the survey's GSD (0.195 m) a 0.1 m crack shows ~15 grey levels, the grain
// of a plain deck almost none at kPieceContrast; the rims of stains reach 12-14, a crack's core 18 and
// more (measured on rendered frames and on the frames of a validation survey, seed 1004).
inline constexpr double kSmoothPx = 1.5;        ///< Gaussian sigma before the black-hat, pixels
inline constexpr double kLineWindowM = 2.5;     ///< black-hat window: dark structures narrower than this, m
inline constexpr double kPieceContrast = 10.0;  ///< black-hat of a crack pixel, grey levels 0-255
inline constexpr int kPeakContrast = 18;        ///< black-hat of a crack's deepest pixel, at least, grey levels
inline constexpr double kMaxPieceWidthM = 2.0;  ///< widest mean width of a piece, m (cracks.max_width_m 1, smoothed)
inline constexpr double kMinElongation = 2.0;   ///< a piece's length over its mean width, at least
inline constexpr double kMinPieceM = 2.0;       ///< shortest crack along its axis, m (cracks.min_length_m 2)

}  // namespace shm::detect
