#include "core/raster.hpp"

namespace shm::core {

size_t fillPolygon(Mask& mask, const Polygon& poly, std::uint8_t value) {
  size_t n = 0;
  forEachPixelIn(poly, mask.width, mask.height, mask.resolution, [&](int r, int c) {
    mask.at(r, c) = value;
    ++n;
  });
  return n;
}

size_t fillBox(Mask& mask, const OrientedBox& box, std::uint8_t value) {
  const auto c = box.corners();
  return fillPolygon(mask, Polygon(c.begin(), c.end()), value);
}

size_t countSet(const Mask& mask) {
  size_t n = 0;
  for (auto v : mask.data) n += v != 0;
  return n;
}

}  // namespace shm::core
