#include "traffic/sumo/net_reader.hpp"

#include "core/error.hpp"
#include "traffic/bridge_geometry.hpp"
#include "traffic/sumo/sumo_call.hpp"
#include "traffic/sumo/sumo_client.hpp"

#include <algorithm>
#include <set>

namespace shm::traffic::sumo {
namespace {

std::string laneEdge(const std::string& lane) { return lane.substr(0, lane.rfind('_')); }

}  // namespace

BridgeNet readLoadedNet(SumoClient& client, const std::string& net, const std::vector<NetEdge>& edges,
                        const std::vector<std::string>& explicit_edges, double shoulder_m) {
  std::set<std::string> ids;
  for (const auto& id : client.edgeIds())
    if (!id.empty() && id[0] != ':') ids.insert(id);
  BridgeNet out;
  if (!explicit_edges.empty()) {
    for (const auto& id : explicit_edges)
      if (!ids.count(id)) throw core::Error("net", "bridge edge '" + id + "' is not in " + net);
    out.bridge_edges = explicit_edges;
  } else {
    for (const auto& e : edges)
      if (ids.count(e.id) && (e.type == "bridge" || client.edgeParameter(e.id, "bridge") == "true"))
        out.bridge_edges.push_back(e.id);
    if (out.bridge_edges.empty()) out.bridge_edges.assign(ids.begin(), ids.end());
  }
  std::sort(out.bridge_edges.begin(), out.bridge_edges.end());
  out.bridge_edges.erase(std::unique(out.bridge_edges.begin(), out.bridge_edges.end()), out.bridge_edges.end());
  const std::set<std::string> onBridge(out.bridge_edges.begin(), out.bridge_edges.end());

  std::vector<core::LaneShape> lanes;
  const auto addLane = [&](const std::string& lane) {
    core::LaneShape l;
    l.id = lane;
    l.edge = laneEdge(lane);
    l.shape = client.laneShape(lane);
    l.width = client.laneWidth(lane);
    lanes.push_back(std::move(l));
  };
  for (const auto& e : edges) {
    if (!ids.count(e.id)) continue;
    RoadEdge r;
    r.id = e.id;
    r.from = e.from;
    r.to = e.to;
    r.lanes = client.laneCount(e.id);
    r.length = client.laneLength(e.id + "_0");
    std::set<std::string> succ;
    for (int i = 0; i < r.lanes; ++i) {
      const std::string lane = e.id + "_" + std::to_string(i);
      const bool bridgeLane = onBridge.count(e.id) > 0;
      if (bridgeLane) addLane(lane);
      r.lane_classes.push_back(client.laneAllowed(lane));
      for (const auto& link : client.laneLinks(lane)) {
        const std::string to = laneEdge(link.lane);
        succ.insert(to);
        // Junction lanes between two bridge edges are deck too, so the deck has no gaps there.
        if (bridgeLane && onBridge.count(to)) {
          std::string internal = link.internal;
          for (int hops = 0; !internal.empty() && hops < 8; ++hops) {
            addLane(internal);
            std::string next;
            for (const auto& l2 : client.laneLinks(internal))
              if (!l2.internal.empty()) next = l2.internal;
            internal = next;
          }
        }
      }
    }
    r.successors.assign(succ.begin(), succ.end());
    out.roads.push_back(std::move(r));
  }
  out.geometry = bridgeGeometry(std::move(lanes), shoulder_m);
  return out;
}

BridgeNet readBridgeNet(const std::string& net, const std::vector<std::string>& bridge_edges, double shoulder_m) {
  const std::vector<NetEdge> edges = readNetEdges(net);
  const auto client = libsumoClient();
  std::vector<std::string> cmd{"sumo", "-n", net};
  cmd.insert(cmd.end(), quietOptions().begin(), quietOptions().end());
  sumoCall("SUMO could not load " + net, [&] {
    client->start(cmd);
    return 0;
  });
  try {
    BridgeNet out = sumoCall("reading " + net, [&] { return readLoadedNet(*client, net, edges, bridge_edges, shoulder_m); });
    client->close();
    return out;
  } catch (...) {
    client->close();
    throw;
  }
}

void writeBridgeRoutes(const std::string& net, const config::TrafficConfig& cfg, double vph_per_lane,
                       const std::string& out) {
  const BridgeNet bridge = readBridgeNet(net, cfg.bridge_edges, cfg.shoulder_m);
  FlowSpec spec;
  spec.vph_per_lane = vph_per_lane;
  spec.mix = cfg.mix;
  spec.max_speed_mps = cfg.max_speed_mps;
  writeRoutes(out, bridgeRoutes(bridge.roads, bridge.bridge_edges), spec);
}

}  // namespace shm::traffic::sumo
