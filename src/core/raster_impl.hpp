#pragma once
// Scanline fill behind forEachPixelIn; included by raster.hpp only.

#include <algorithm>
#include <cmath>

namespace shm::core {

template <typename Fn>
void forEachPixelIn(const Polygon& poly, int width, int height, double resolution, Fn&& fn) {
  if (poly.size() < 3 || width <= 0 || height <= 0) return;
  double ymin = poly[0].y(), ymax = poly[0].y();
  for (const Vec2& p : poly) {
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  const int r0 = std::max(0, int(std::floor(ymin / resolution - 0.5)));
  const int r1 = std::min(height - 1, int(std::ceil(ymax / resolution - 0.5)));
  std::vector<double> xs;
  const size_t n = poly.size();
  for (int row = r0; row <= r1; ++row) {
    const double y = (row + 0.5) * resolution;
    xs.clear();
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
      const Vec2& a = poly[i];
      const Vec2& b = poly[j];
      if ((a.y() > y) != (b.y() > y)) xs.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Pixel centres (col + 0.5) * res inside [xs[k], xs[k+1]).
      const int c0 = std::max(0, int(std::ceil(xs[k] / resolution - 0.5)));
      const int c1 = std::min(width - 1, int(std::ceil(xs[k + 1] / resolution - 0.5)) - 1);
      for (int col = c0; col <= c1; ++col) fn(row, col);
    }
  }
}

}  // namespace shm::core
