#pragma once
// Entry point of the traffic layer for the apps and the env module: one call builds the configured
// traffic source for a net, together with the deck geometry read from that net.
//
//   auto t = traffic::makeTraffic(cfg.traffic, {net, seed});
//   traffic::Occupancy occ(t.geometry, cfg.traffic.occupancy_resolution_m);
//   traffic::TrafficStats stats;
//   while (t.source->time() < duration) { t.source->advance(step); occ.update(t.source->footprints()); stats.add(occ); }

#include "config/traffic.hpp"
#include "core/bridge.hpp"
#include "traffic/traffic_source.hpp"

#include <memory>
#include <string>

namespace shm::traffic {

struct Traffic {
  core::BridgeGeometry geometry;          ///< the deck, from the net's bridge edges
  std::unique_ptr<TrafficSource> source;  ///< at time 0, warm-up done
};

/// Builds the source of cfg.backend: Libsumo (embedded, default), Traci (cfg.gui: sumo-gui), Fcd
/// (replays cfg.fcd_input; its sizes sidecar or the route files give vehicle sizes) or None
/// (NoTraffic). Every backend reads the deck from `run.net`. Throws core::Error naming the net,
/// edge, file or value at fault.
Traffic makeTraffic(const config::TrafficConfig& cfg, const TrafficRun& run);

/// The deck of `net` alone (bridge edges as in makeTraffic), for tools that need no traffic.
core::BridgeGeometry readDeck(const config::TrafficConfig& cfg, const std::string& net);

}  // namespace shm::traffic
