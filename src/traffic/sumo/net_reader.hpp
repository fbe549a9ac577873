#pragma once
// The bridge part of a SUMO net as SUMO loads it: bridge edges, the lane polygons of the deck
// (shape + width; junction lanes between two bridge edges included, so the deck has no gaps) and
// the road graph the generated flows run on, with each lane's allowed vehicle classes.

#include "config/traffic.hpp"
#include "core/bridge.hpp"
#include "traffic/flows.hpp"
#include "traffic/net_file.hpp"

#include <string>
#include <vector>

namespace shm::traffic::sumo {

class SumoClient;

/// The bridge part of a SUMO net, as read from the loaded network.
struct BridgeNet {
  core::BridgeGeometry geometry;          ///< lanes of the bridge edges (+ junction lanes between them)
  std::vector<std::string> bridge_edges;  ///< the chosen bridge edges, sorted
  std::vector<RoadEdge> roads;            ///< every normal edge with its successors and lane permissions
};

/// Reads the bridge from the net `client` has loaded; `edges` are the net file's normal edges
/// (readNetEdges: libsumo 1.15 has no edge type getter). Bridge edges: `explicit_edges` (an unknown
/// id throws core::Error("net", "bridge edge 'X' is not in <net>")), else edges of type "bridge"
/// or with parameter bridge=true, else every normal edge.
BridgeNet readLoadedNet(SumoClient& client, const std::string& net, const std::vector<NetEdge>& edges,
                        const std::vector<std::string>& explicit_edges, double shoulder_m);

/// Reads the bridge of `net` with an embedded SUMO that is closed again (bridge edges as above).
/// Throws core::Error("net", ...) for a missing or non-network file before SUMO sees it.
BridgeNet readBridgeNet(const std::string& net, const std::vector<std::string>& bridge_edges, double shoulder_m);

/// Writes the route file the sources generate for `net` at `vph_per_lane` (FlowSpec from cfg), for
/// scripts and benchmarks that run SUMO themselves.
void writeBridgeRoutes(const std::string& net, const config::TrafficConfig& cfg, double vph_per_lane,
                       const std::string& out);

}  // namespace shm::traffic::sumo
