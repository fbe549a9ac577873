#pragma once
// A row-major raster over a rectangle of the deck frame: pixel (i, j) covers
// x in [j*res, (j+1)*res), y in [i*res, (i+1)*res). Shapes are filled by pixel centre,
// so a shape covers a pixel exactly when it contains the pixel's centre.

#include "core/geometry.hpp"

#include <cstdint>
#include <vector>

namespace shm::core {

template <typename T>
struct Raster {
  int width = 0;           ///< pixels along deck x
  int height = 0;          ///< pixels along deck y
  double resolution = 1.0; ///< m per pixel
  std::vector<T> data;     ///< height * width values, row-major

  Raster() = default;
  Raster(int w, int h, double res, T fill = T{}) : width(w), height(h), resolution(res), data(size_t(w) * h, fill) {}

  T& at(int row, int col) { return data[size_t(row) * width + col]; }
  const T& at(int row, int col) const { return data[size_t(row) * width + col]; }
  bool inside(int row, int col) const { return row >= 0 && col >= 0 && row < height && col < width; }
  /// Centre of pixel (row, col) in the raster's frame.
  Vec2 centre(int row, int col) const { return {(col + 0.5) * resolution, (row + 0.5) * resolution}; }
};

using Mask = Raster<std::uint8_t>;

/// Calls fn(row, col) for every pixel whose centre lies inside `poly` (any simple polygon),
/// clipped to a width x height raster of the given resolution.
template <typename Fn>
void forEachPixelIn(const Polygon& poly, int width, int height, double resolution, Fn&& fn);

/// Sets every pixel of `mask` whose centre lies inside `poly` to `value`; returns how many were set.
size_t fillPolygon(Mask& mask, const Polygon& poly, std::uint8_t value = 1);

/// Fills an oriented box; returns how many pixels were set.
size_t fillBox(Mask& mask, const OrientedBox& box, std::uint8_t value = 1);

/// Number of non-zero pixels.
size_t countSet(const Mask& mask);

}  // namespace shm::core

#include "core/raster_impl.hpp"
