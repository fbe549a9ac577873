#include "env/detection_log.hpp"

#include <algorithm>

namespace shm::env {

double detectionGap(const detect::Detection& a, const detect::Detection& b) {
  const auto oneWay = [](const detect::Detection& d, const detect::Detection& o) {
    const core::Polyline axis = o.axis.empty() ? core::Polyline{o.region.center} : o.axis;
    return std::max(0.0, detect::distanceToRegion(d, axis) - 0.5 * o.region.width);
  };
  return std::min(oneWay(a, b), oneWay(b, a));
}

bool DetectionLog::near(const detect::Detection& d, const detect::Detection& other) const {
  // Regions whose centres are further apart than both half-diagonals plus the radius cannot be near:
  // a cheap test before the segment geometry, since the log grows over a long episode.
  const double reach = 0.5 * (d.region.length + d.region.width + other.region.length + other.region.width) + radius_;
  if ((d.region.center - other.region.center).squaredNorm() > reach * reach) return false;
  return detectionGap(d, other) <= radius_;
}

std::vector<size_t> DetectionLog::fresh(const std::vector<detect::Detection>& found) const {
  std::vector<size_t> out;
  for (size_t i = 0; i < found.size(); ++i) {
    const detect::Detection& d = found[i];
    const bool seen = std::any_of(log_.begin(), log_.end(), [&](const LoggedDetection& l) { return near(d, l.detection); }) ||
                      std::any_of(out.begin(), out.end(), [&](size_t j) { return near(d, found[j]); });
    if (!seen) out.push_back(i);
  }
  return out;
}

}  // namespace shm::env
