#include "detect/matching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shm::detect {

using core::Vec2;

namespace {

// Nearest of several polylines to the detection: {index, gap}; index -1 when none is within tol.
template <typename Lines>
std::pair<int, double> nearest(const Detection& d, const std::vector<Lines>& features, double tol) {
  int best = -1;
  double gap = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < features.size(); ++i)
    for (const core::Polyline& l : features[i]) {
      const double g = distanceToRegion(d, l);
      if (g <= tol && g < gap) best = int(i), gap = g;
    }
  return {best, gap};
}

}  // namespace

std::string toString(MatchKind kind) {
  switch (kind) {
    case MatchKind::TrueCrack: return "true_crack";
    case MatchKind::FalseCrack: return "false_crack";
    case MatchKind::Vehicle: return "vehicle";
    case MatchKind::Other: return "other";
  }
  return "other";
}

double distanceToRegion(const Detection& d, const core::Polyline& line) {
  if (line.empty()) return std::numeric_limits<double>::infinity();
  const Vec2 a = d.axis.empty() ? d.region.center : d.axis.front();
  const Vec2 b = d.axis.empty() ? d.region.center : d.axis.back();
  double best = std::numeric_limits<double>::infinity();
  if (line.size() == 1) best = core::pointSegmentDistance(line[0], a, b);
  for (size_t i = 1; i < line.size(); ++i) best = std::min(best, core::segmentDistance(a, b, line[i - 1], line[i]));
  return std::max(0.0, best - 0.5 * d.region.width);
}

MatchResult matchDetections(const std::vector<Detection>& detections, const deck::GroundTruth& truth,
                            const std::vector<core::OrientedBox>& vehicles, double tolerance_m) {
  std::vector<std::vector<core::Polyline>> cracks, falses;
  for (const deck::Crack& c : truth.cracks) cracks.push_back(c.spine);
  for (const deck::FalseCrack& f : truth.false_cracks) falses.push_back(f.lines);

  MatchResult out;
  out.crack_found.assign(truth.cracks.size(), 0);
  for (const Detection& d : detections) {
    Match m;
    if (auto [i, gap] = nearest(d, cracks, tolerance_m); i >= 0) {
      m = {MatchKind::TrueCrack, i, gap};
      out.crack_found[size_t(i)] = 1;
    } else if (auto [j, gap2] = nearest(d, falses, tolerance_m); j >= 0) {
      m = {MatchKind::FalseCrack, j, gap2};
    } else {
      for (size_t v = 0; v < vehicles.size(); ++v) {
        const core::OrientedBox& box = vehicles[v];
        const Vec2 rel = d.region.center - box.center, u = core::direction(box.heading);
        const double along = std::abs(rel.dot(u)), across = std::abs(core::cross(u, rel));
        if (along <= 0.5 * box.length + tolerance_m && across <= 0.5 * box.width + tolerance_m) {
          m = {MatchKind::Vehicle, int(v), 0.0};
          break;
        }
      }
    }
    (m.kind == MatchKind::TrueCrack ? out.true_positives : out.false_detections)++;
    out.matches.push_back(m);
  }
  out.cracks_detected = int(std::count(out.crack_found.begin(), out.crack_found.end(), 1));
  return out;
}

}  // namespace shm::detect
