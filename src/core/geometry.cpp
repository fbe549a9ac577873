#include "core/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shm::core {

Vec2 direction(double heading) { return {std::cos(heading), std::sin(heading)}; }

std::array<Vec2, 4> OrientedBox::corners() const {
  const Vec2 u = direction(heading) * (0.5 * length);
  const Vec2 v = Vec2(-std::sin(heading), std::cos(heading)) * (0.5 * width);
  return {center - u - v, center + u - v, center + u + v, center - u + v};
}

Vec2 Frame2::toLocal(const Vec2& p) const {
  const Vec2 d = p - origin;
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

Vec2 Frame2::toParent(const Vec2& p) const {
  const double c = std::cos(angle), s = std::sin(angle);
  return origin + Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y());
}

double signedArea(const Polygon& poly) {
  double a = 0.0;
  for (size_t i = 0, n = poly.size(); i < n; ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

bool contains(const Polygon& poly, const Vec2& p) {
  bool inside = false;
  for (size_t i = 0, n = poly.size(), j = n - 1; i < n; j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

double length(const Polyline& line) {
  double l = 0.0;
  for (size_t i = 1; i < line.size(); ++i) l += (line[i] - line[i - 1]).norm();
  return l;
}

std::vector<Polygon> thickenPolyline(const Polyline& line, double width) {
  std::vector<Polygon> quads;
  const double h = 0.5 * width;
  for (size_t i = 1; i < line.size(); ++i) {
    const Vec2 d = line[i] - line[i - 1];
    const double len = d.norm();
    if (len <= 0.0) continue;
    const Vec2 n = Vec2(-d.y(), d.x()) / len * h;
    quads.push_back({line[i - 1] - n, line[i] - n, line[i] + n, line[i - 1] + n});
    // Wedge at the joint to the next segment so a bend leaves no gap on its outer side.
    if (i + 1 < line.size()) {
      const Vec2 e = line[i + 1] - line[i];
      const double elen = e.norm();
      if (elen <= 0.0) continue;
      const Vec2 m = Vec2(-e.y(), e.x()) / elen * h;
      quads.push_back({line[i], line[i] + n, line[i] + m});
      quads.push_back({line[i], line[i] - m, line[i] - n});
    }
  }
  return quads;
}

double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double segmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) return 0.0;  // proper crossing
  return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d), pointSegmentDistance(c, a, b),
                   pointSegmentDistance(d, a, b)});
}

std::array<Vec2, 2> bounds(const std::vector<Vec2>& pts) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec2 lo(inf, inf), hi(-inf, -inf);
  for (const Vec2& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

}  // namespace shm::core
