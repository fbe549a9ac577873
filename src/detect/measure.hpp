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

#include "core/raster.hpp"
#include "deck/image.hpp"
#include "detect/detection.hpp"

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

}  // namespace shm::detect
