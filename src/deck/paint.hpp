#pragma once
// Markings painted onto the deck: strokes (centre line with a width per vertex) and fills
// (polygons), each with a target grey tone and an opacity. Cracks, false cracks and lane
// markings are all made of them, so the texture, the ground-truth mask and the placement
// clearance use one geometry. Coordinates are deck metres.

#include "core/geometry.hpp"
#include "core/raster.hpp"

#include <cstdint>
#include <vector>

namespace shm::deck {

struct Stroke {
  core::Polyline centre;       ///< m
  std::vector<double> widths;  ///< full width at each centre vertex, m
  double tone = 0.0;           ///< grey level the stroke pulls the surface towards, 0-255
  double alpha = 1.0;          ///< opacity, 0-1
};

struct Fill {
  core::Polygon outline;       ///< m
  double tone = 0.0;           ///< 0-255
  double alpha = 1.0;          ///< 0-1
};

struct Marking {
  std::vector<Stroke> strokes;
  std::vector<Fill> fills;
};

/// One pixel a marking covers and with what opacity.
struct PixelCover {
  int row, col;
  float alpha;
};

/// `p` rotated by `angle` rad about the origin.
core::Vec2 rotate(const core::Vec2& p, double angle);

/// The marking rotated by `angle` about the origin, then moved by `offset` (a rigid placement).
Marking transformed(const Marking& m, const core::Vec2& offset, double angle);

/// Pixels of a w x h raster (resolution m/px) whose centre a stroke covers, each once, with the
/// stroke's opacity. A segment narrower than one pixel is drawn one pixel wide with its opacity
/// scaled by width / pixel, the way a camera pixel integrates a hairline.
std::vector<PixelCover> strokePixels(const Stroke& s, int w, int h, double resolution);

/// Pixels whose centre a fill covers, with the fill's opacity.
std::vector<PixelCover> fillPixels(const Fill& f, int w, int h, double resolution);

/// One pixel a marking blends towards its tone.
struct PaintedPixel {
  int row, col;
  float alpha;  ///< opacity, 0-1
  double tone;  ///< 0-255
};

/// The pixels `paint` blends, in the order it blends them (fills, then strokes).
std::vector<PaintedPixel> paintedPixels(const Marking& m, int w, int h, double resolution);

/// One pixel blended towards `tone`: v + alpha * (tone - v), rounded and clamped to 0-255.
std::uint8_t blend(std::uint8_t v, float alpha, double tone);

/// Blends every pixel the marking covers towards its tone (blend).
void paint(core::Raster<std::uint8_t>& grey, const Marking& m);

/// Sets every pixel the marking covers to `value`; returns how many were set.
size_t markPixels(core::Mask& mask, const Marking& m, std::uint8_t value);

/// Points on the painted outline (both edges of every stroke, every fill vertex), for
/// inside-the-deck tests.
std::vector<core::Vec2> outlinePoints(const Marking& m);

/// Smallest gap between the painted extents of two markings, m; 0 when they touch or overlap.
double clearance(const Marking& a, const Marking& b);

/// Distance from `p` to a polyline, m.
double distanceTo(const core::Polyline& line, const core::Vec2& p);

}  // namespace shm::deck
