#pragma once
// Where the vehicles that may overlap the deck are (pure geometry, no SUMO). A vehicle's footprint
// lies within `reach` of its reported front position, so every vehicle overlapping the deck has
// its front inside the deck rectangle grown by the reach (plus half a lane width, or a fixed
// lateral allowance where lanes are not known, for lateral offsets). TraCI asks SUMO for the
// vehicles within a radius of the deck centre that covers that grown rectangle; libsumo reads the
// lanes whose shape passes through it, limited to the span of lane positions that does.

#include "core/bridge.hpp"
#include "core/geometry.hpp"

#include <string>
#include <vector>

namespace shm::traffic::sumo {

/// m, lateral offset allowance of a front position when lanes are not known (the TraCI context).
inline constexpr double kLateralAllowance_m = 5.0;

/// A lane's shape in deck coordinates.
struct LaneGeom {
  std::string id;
  std::vector<core::Vec2> deck;  ///< shape in deck coordinates, m
  double pos_per_shape = 1.0;    ///< lane position per m along the shape
  double length_m = 0.0;         ///< lane length, m
  double half_width_m = 0.0;     ///< m
};

/// A lane whose vehicles may overlap the deck: those with lane position in [from_m, to_m].
struct Candidate {
  std::string lane;
  double from_m = 0.0, to_m = 0.0;
  bool whole = true;  ///< every position on the lane qualifies
};

/// The lanes (in the order given) that pass through the deck rectangle grown by `reach_m` plus
/// half their width, with the span of lane positions inside it, widened by 1 m at both ends.
std::vector<Candidate> candidateLanes(const std::vector<LaneGeom>& lanes, const core::BridgeGeometry& deck,
                                      double reach_m);

/// Radius around the deck centre covering the deck rectangle grown by `reach_m` + the lateral allowance.
double contextRadius(const core::BridgeGeometry& deck, double reach_m);

}  // namespace shm::traffic::sumo
