#pragma once
// Traffic the tool makes itself for a net without route files: one route per bridge corridor and
// direction (upstream approach -> chain of bridge edges -> downstream approach), one random flow
// per lane of the corridor at the configured veh/h per lane, and the vehicle-type mix as a SUMO
// vTypeDistribution. Pure: the road graph comes in (read by sumo/ from the loaded net), XML out.

#include "config/traffic.hpp"

#include <string>
#include <vector>

namespace shm::traffic {

/// A normal edge of the road graph.
struct RoadEdge {
  std::string id;
  std::string from, to;                 ///< junction ids (to tell U-turns apart)
  int lanes = 1;
  double length = 0.0;                  ///< m
  std::vector<std::string> successors;  ///< edges reachable through a connection
  std::vector<std::vector<std::string>> lane_classes;  ///< per lane, the vClasses allowed on it (empty or missing: all)
};

/// A route that crosses the bridge along one corridor in one direction.
struct BridgeRoute {
  std::string id;
  std::vector<std::string> edges;  ///< upstream approach (if any), bridge edges, downstream (if any)
  size_t first_bridge = 0;         ///< index in edges of the first bridge edge
  size_t last_bridge = 0;          ///< index in edges of the last bridge edge
  int lanes = 1;                   ///< lanes of the first bridge edge: one flow per open lane
  int entry_lanes = 1;             ///< lanes of edges.front(), where vehicles are inserted
  std::vector<std::vector<std::string>> lane_classes;   ///< per lane of the first bridge edge, vClasses allowed (empty: all)
  std::vector<std::vector<std::string>> entry_classes;  ///< per lane of edges.front(), vClasses allowed (empty: all)
};

/// Routes covering every bridge edge in its direction of travel. A corridor starts at a bridge edge
/// without a bridge predecessor and follows bridge successors (preferring ones not yet covered)
/// until it leaves the bridge; bridge edges left over (reached only by branching) start corridors
/// of their own. Each corridor is extended by one upstream and one downstream non-bridge edge
/// (not a U-turn) where the net has one, so vehicles arrive at speed and leave the deck whole.
/// Deterministic: the same net always gives the same routes. Ids: "shm.r<i>".
std::vector<BridgeRoute> bridgeRoutes(const std::vector<RoadEdge>& roads, const std::vector<std::string>& bridge);

/// What the generated route file carries.
struct FlowSpec {
  double vph_per_lane = 0.0;      ///< veh/h per lane and direction (0: types and routes only), <= 3600
  config::VehicleMix mix;         ///< type shares, normalised here
  double max_speed_mps = 27.78;   ///< vehicles' maximum speed, m/s
  double end_s = 1e7;             ///< flows run from 0 to this simulated time, s
  bool exit_routes = false;       ///< also route "<id>.exit", the downstream edge alone (density jam's signals)
};

/// Whether a lane that allows `classes` (SUMO vClass names; empty: every class) admits `vclass`.
bool laneAllows(const std::vector<std::string>& classes, const std::string& vclass);

/// Lane `lane` of a lane list `classes` (RoadEdge::lane_classes layout) admits every vClass of
/// `mix` with a positive share: a shoulder or an emergency lane does not, so no flow starts there.
bool laneOpen(const std::vector<std::vector<std::string>>& classes, int lane, const config::VehicleMix& mix);

/// The lanes of r's first bridge edge open to `mix` (laneOpen), in index order.
std::vector<int> openLanes(const BridgeRoute& r, const config::VehicleMix& mix);

/// SUMO route XML: vTypeDistribution "mix" (passenger 5 x 1.8 m, delivery 6.5 x 2.16 m, truck
/// 7.1 x 2.4 m, bus 12 x 2.5 m: SUMO 1.15's vClass defaults), for each route "<id>" and its
/// bridge-only part "<id>.deck", with exit_routes "<id>.exit" (the edge after the deck, where
/// there is one), and one flow "<id>.l<lane>" per open lane (openLanes) with
/// probability vph/3600 per second, departing on the same lane of the entry edge when that lane
/// exists and is open, else on a free one.
/// Throws core::Error("traffic", ...) for a mix of all zeros or a flow above 3600 veh/h per lane.
std::string routesXml(const std::vector<BridgeRoute>& routes, const FlowSpec& spec);

/// Writes routesXml() to `path`; throws core::Error("traffic", "cannot write '<path>'").
void writeRoutes(const std::string& path, const std::vector<BridgeRoute>& routes, const FlowSpec& spec);

}  // namespace shm::traffic
