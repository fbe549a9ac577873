#pragma once
// The deck as a function of the bridge lanes: principal axis, deck frame, deck area; and how a
// SUMO vehicle state becomes a footprint on that deck. Pure geometry, no SUMO.

#include "core/bridge.hpp"
#include "core/geometry.hpp"

#include <vector>

namespace shm::traffic {

/// Deck geometry from the bridge lanes (net coordinates) plus a shoulder of `shoulder_m` around
/// each lane (sides and ends), m.
/// The deck x axis is the principal axis of the lane centre lines (PCA of the lines weighted by
/// length, so diagonal and curved bridges align with their span), pointing towards +x of the net
/// (towards +y if the span runs exactly north-south). The origin is put where the deck area has
/// its minimum x and y, so the deck fills [0, length] x [0, breadth] and the UAV base corner
/// (0, 0) is the same for every run. Throws core::Error("net", ...) when there are no lanes.
core::BridgeGeometry bridgeGeometry(std::vector<core::LaneShape> lanes, double shoulder_m);

/// Direction of the principal axis of polylines, rad in (-pi/2, pi/2] (lines weighted by length).
double principalAxis(const std::vector<core::Polyline>& lines);

/// Footprint of a SUMO vehicle in deck coordinates. SUMO reports the centre of the FRONT bumper
/// (x, y in net coordinates, m) and the heading in degrees clockwise from north (+y); the body of
/// `length` x `width` m lies behind that point.
core::OrientedBox footprintFromSumo(double x, double y, double angle_deg, double length, double width,
                                    const core::Frame2& frame);

/// Whether a box (deck coordinates) overlaps the deck area of `deck` (separating-axis test against
/// each convex area piece).
bool overlapsDeck(const core::OrientedBox& box, const core::BridgeGeometry& deck);

}  // namespace shm::traffic
