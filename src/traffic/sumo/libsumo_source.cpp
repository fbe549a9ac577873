// Embedded SUMO: libsumo runs the simulation inside this process (no sockets, ~an order of
// magnitude faster than TraCI). Also reads nets for the sources that need only the geometry.
#include <libsumo/libsumo.h>

#include "traffic/sumo/sumo_impl.hpp"

namespace shm::traffic::sumo {

namespace {
struct Libsumo {
  using Simulation = libsumo::Simulation;
  using Edge = libsumo::Edge;
  using Lane = libsumo::Lane;
  using Vehicle = libsumo::Vehicle;
  using VehicleType = libsumo::VehicleType;
  using POI = libsumo::POI;
  static constexpr bool traci = false;
};
}  // namespace

std::unique_ptr<SumoSource> startEmbedded(const config::TrafficConfig& cfg, const SumoRun& run) {
  return std::make_unique<SumoSourceImpl<Libsumo>>(cfg, run, "sumo");
}

BridgeNet readBridgeNet(const std::string& net, const std::vector<std::string>& bridge_edges, double shoulder_m) {
  const std::vector<NetEdge> edges = readNetEdges(net);
  std::vector<std::string> cmd{"sumo", "-n", net};
  cmd.insert(cmd.end(), kQuiet.begin(), kQuiet.end());
  sumoCall("SUMO could not load " + net, [&] {
    libsumo::Simulation::start(cmd);
    return 0;
  });
  try {
    BridgeNet out = sumoCall("reading " + net, [&] { return readLoadedNet<Libsumo>(net, edges, bridge_edges, shoulder_m); });
    libsumo::Simulation::close();
    return out;
  } catch (...) {
    libsumo::Simulation::close();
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
