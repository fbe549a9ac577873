#pragma once
// Plane geometry shared by the traffic, deck and env modules. Units are metres and radians;
// angles are counter-clockwise from the +x axis.

#include <Eigen/Core>
#include <array>
#include <vector>

namespace shm::core {

using Vec2 = Eigen::Vector2d;
using Polyline = std::vector<Vec2>;
using Polygon = std::vector<Vec2>;  ///< simple polygon, vertices in order, not closed

/// Rectangle of `length` along `heading` and `width` across it, centred at `center`.
struct OrientedBox {
  Vec2 center = Vec2::Zero();
  double length = 0.0;   ///< m, along the heading
  double width = 0.0;    ///< m, across the heading
  double heading = 0.0;  ///< rad, CCW from +x

  /// The four corners, counter-clockwise.
  std::array<Vec2, 4> corners() const;
};

/// Rigid 2-D transform from a parent frame (SUMO net) into a local frame (deck): x' = R(-angle)(x - origin).
struct Frame2 {
  Vec2 origin = Vec2::Zero();
  double angle = 0.0;  ///< rad, direction of the local +x axis in the parent frame

  Vec2 toLocal(const Vec2& p) const;
  Vec2 toParent(const Vec2& p) const;
  double headingToLocal(double heading) const { return heading - angle; }
};

/// Unit vector of a heading in radians.
Vec2 direction(double heading);

/// Signed area (positive for counter-clockwise).
double signedArea(const Polygon& poly);

/// Even-odd point-in-polygon test.
bool contains(const Polygon& poly, const Vec2& p);

/// Total length of a polyline.
double length(const Polyline& line);

/// Convex quadrilaterals covering a polyline thickened to `width` (one quad per segment, plus
/// wedges at bends so the union has no gaps). Used to turn a lane shape into deck area.
std::vector<Polygon> thickenPolyline(const Polyline& line, double width);

/// z component of the 2-D cross product a x b.
double cross(const Vec2& a, const Vec2& b);

/// Distance from `p` to the segment [a, b].
double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b);

/// Distance between the segments [a, b] and [c, d]; 0 when they cross.
double segmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

/// Axis-aligned bounding box of points: {min, max}.
std::array<Vec2, 2> bounds(const std::vector<Vec2>& pts);

}  // namespace shm::core
