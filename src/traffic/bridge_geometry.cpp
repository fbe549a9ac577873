#include "traffic/bridge_geometry.hpp"

#include "core/error.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

namespace shm::traffic {

namespace {

// Projections of a convex polygon on an axis: {min, max}.
std::array<double, 2> project(const std::vector<core::Vec2>& pts, const core::Vec2& axis) {
  double lo = pts[0].dot(axis), hi = lo;
  for (const core::Vec2& p : pts) {
    const double d = p.dot(axis);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return {lo, hi};
}

// Separating-axis test for two convex polygons (any vertex order).
bool convexOverlap(const std::vector<core::Vec2>& a, const std::vector<core::Vec2>& b) {
  for (const auto* poly : {&a, &b}) {
    const size_t n = poly->size();
    for (size_t i = 0; i < n; ++i) {
      const core::Vec2 e = (*poly)[(i + 1) % n] - (*poly)[i];
      const core::Vec2 axis(-e.y(), e.x());
      if (axis.squaredNorm() == 0.0) continue;
      const auto pa = project(a, axis), pb = project(b, axis);
      if (pa[1] < pb[0] || pb[1] < pa[0]) return false;
    }
  }
  return true;
}

// Lengthens a polyline by `d` m beyond both ends, along its end segments, so the shoulder
// surrounds a lane at its ends as well as along its sides.
void extendEnds(core::Polyline& line, double d) {
  if (line.size() < 2 || d <= 0.0) return;
  const core::Vec2 a = line[0] - line[1], b = line[line.size() - 1] - line[line.size() - 2];
  if (a.norm() > 0.0) line.front() += a.normalized() * d;
  if (b.norm() > 0.0) line.back() += b.normalized() * d;
}

}  // namespace

double principalAxis(const std::vector<core::Polyline>& lines) {
  // Second moments of the lines as uniform mass densities: each segment a->b contributes
  // L * (a a' + b b')/3 + L * (a b' + b a')/6, its mean L * (a + b)/2.
  double mass = 0.0;
  core::Vec2 first = core::Vec2::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (const auto& line : lines) {
    for (size_t i = 1; i < line.size(); ++i) {
      const core::Vec2 &a = line[i - 1], &b = line[i];
      const double l = (b - a).norm();
      mass += l;
      first += l * 0.5 * (a + b);
      second += l * ((a * a.transpose() + b * b.transpose()) / 3.0 + (a * b.transpose() + b * a.transpose()) / 6.0);
    }
  }
  if (mass <= 0.0) return 0.0;
  const core::Vec2 mean = first / mass;
  const Eigen::Matrix2d cov = second / mass - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  // An isotropic layout has no principal axis; keep the net's x axis then.
  if (eig.eigenvalues()(1) - eig.eigenvalues()(0) <= 1e-9 * std::max(1.0, eig.eigenvalues()(1))) return 0.0;
  double angle = std::atan2(eig.eigenvectors()(1, 1), eig.eigenvectors()(0, 1));
  constexpr double half = std::numbers::pi / 2;
  if (angle <= -half + 1e-12) angle += std::numbers::pi;
  if (angle > half + 1e-12) angle -= std::numbers::pi;
  return angle;
}

core::BridgeGeometry bridgeGeometry(std::vector<core::LaneShape> lanes, double shoulder_m) {
  std::vector<core::Polyline> lines;
  for (const auto& lane : lanes)
    if (lane.shape.size() >= 2) lines.push_back(lane.shape);
  if (lines.empty()) throw core::Error("net", "the bridge has no lanes with a shape");

  core::BridgeGeometry g;
  g.frame.angle = principalAxis(lines);
  // Area in a frame rotated to the axis, then shifted so its minimum corner is the origin.
  std::vector<core::Vec2> all;
  for (const auto& lane : lanes) {
    core::Polyline local;
    for (const core::Vec2& p : lane.shape) local.push_back(g.frame.toLocal(p));
    extendEnds(local, shoulder_m);
    for (auto& piece : core::thickenPolyline(local, lane.width + 2.0 * shoulder_m)) {
      all.insert(all.end(), piece.begin(), piece.end());
      g.area.push_back(std::move(piece));
    }
  }
  const auto box = core::bounds(all);
  for (auto& piece : g.area)
    for (core::Vec2& p : piece) p -= box[0];
  g.frame.origin = g.frame.toParent(box[0]);
  g.length = box[1].x() - box[0].x();
  g.breadth = box[1].y() - box[0].y();
  g.lanes = std::move(lanes);
  return g;
}

core::OrientedBox footprintFromSumo(double x, double y, double angle_deg, double length, double width,
                                    const core::Frame2& frame) {
  // SUMO: 0 deg = north (+y), clockwise; ours: rad counter-clockwise from +x.
  const double heading = std::numbers::pi / 2 - angle_deg * std::numbers::pi / 180.0;
  const core::Vec2 front(x, y);
  const core::Vec2 centre = front - core::direction(heading) * (0.5 * length);
  core::OrientedBox box;
  box.center = frame.toLocal(centre);
  box.heading = std::remainder(frame.headingToLocal(heading), 2.0 * std::numbers::pi);
  box.length = length;
  box.width = width;
  return box;
}

bool overlapsDeck(const core::OrientedBox& box, const core::BridgeGeometry& deck) {
  const auto c = box.corners();
  const std::vector<core::Vec2> corners(c.begin(), c.end());
  const auto bb = core::bounds(corners);
  if (bb[1].x() < 0.0 || bb[1].y() < 0.0 || bb[0].x() > deck.length || bb[0].y() > deck.breadth) return false;
  for (const auto& piece : deck.area) {
    const auto pb = core::bounds(piece);
    if (pb[1].x() < bb[0].x() || pb[0].x() > bb[1].x() || pb[1].y() < bb[0].y() || pb[0].y() > bb[1].y()) continue;
    if (convexOverlap(corners, piece)) return true;
  }
  return false;
}

}  // namespace shm::traffic
