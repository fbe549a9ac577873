#pragma once
// SUMO as a TrafficSource: embedded (libsumo, in this process) or over TraCI (sumo / sumo-gui as a
// separate process on a free loopback port, driven through libtraci). Both run the same code on
// the same arguments, so for one seed they give the same vehicles. This header names no SUMO type;
// the SUMO headers are included only by this folder's .cpp files.
//
// Vehicle data per step. TraCI (every getter a socket round trip): one context subscription on a
// point of interest at the deck centre returns position, angle, type and speed of every vehicle
// whose front lies within a radius covering the deck rectangle grown by the reach (>= 30 m and
// >= the diagonal of the largest vehicle type seen, + 5 m lateral allowance). Embedded (libsumo,
// getters are direct calls, and cheaper than libsumo's subscription results, which build a map of
// shared results per vehicle and value): the lanes (internal ones included) whose shape passes
// through the grown rectangle are found once, with the span of lane positions that does; per step
// the source reads the vehicles on them (plus parked ones) with getters. Length and width come
// from the vehicle type, read once per type. Both keep the footprints that overlap the deck area,
// ordered by id, so for one seed they give the same footprints.
//
// Fixed-count mode (TrafficConfig.fixed_count = N >= 0): no flows; N "passenger" vehicles drive
// routes made of bridge edges only, spread over the bridge corridors and their lanes. Before every
// step a managed vehicle that could reach the end of its last bridge edge within that step
// (lane position + 2 x speed x step + 1 m >= edge length) is moved back with moveTo to the first
// bridge edge of its route (same lane index, front at one vehicle length + 1 m), so no vehicle can
// leave the deck. Collisions are ignored (--collision.action none) and teleports disabled
// (--time-to-teleport -1), so SUMO never removes one. The count is checked after warm-up and
// after every step; a violation raises core::Error rather than passing silently.

#include "config/traffic.hpp"
#include "core/bridge.hpp"
#include "traffic/flows.hpp"
#include "traffic/traffic_source.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace shm::traffic::sumo {

/// The bridge part of a SUMO net, as read from the loaded network.
struct BridgeNet {
  core::BridgeGeometry geometry;          ///< lanes of the bridge edges (+ junction lanes between them)
  std::vector<std::string> bridge_edges;  ///< the chosen bridge edges, sorted
  std::vector<RoadEdge> roads;            ///< every normal edge with its successors
};

/// Per-run inputs the traffic config does not hold.
struct SumoRun {
  std::string net;                       ///< SUMO .net.xml
  std::uint64_t seed = 0;                ///< SUMO --seed (taken modulo 2^31)
  std::vector<std::string> route_files;  ///< used instead of generated flows (not in fixed-count mode)
};

class SumoSource : public TrafficSource {
public:
  /// The deck as read from the net SUMO runs.
  virtual const core::BridgeGeometry& geometry() const = 0;
};

/// Reads the bridge of `net` with an embedded SUMO that is closed again. Bridge edges: the
/// explicit list (an unknown id throws core::Error("net", "bridge edge 'X' is not in <net>")),
/// else edges of type "bridge" or with parameter bridge=true, else every normal edge. Throws
/// core::Error("net", ...) for a missing or non-network file before SUMO sees it.
BridgeNet readBridgeNet(const std::string& net, const std::vector<std::string>& bridge_edges, double shoulder_m);

/// Writes the route file the sources generate for `net` at `vph_per_lane` (FlowSpec from cfg), for
/// scripts and benchmarks that run SUMO themselves.
void writeBridgeRoutes(const std::string& net, const config::TrafficConfig& cfg, double vph_per_lane,
                       const std::string& out);

/// Embedded libsumo source; one per process at a time (core::Error otherwise).
std::unique_ptr<SumoSource> startEmbedded(const config::TrafficConfig& cfg, const SumoRun& run);

/// TraCI source: starts `sumo` (or `sumo-gui` when cfg.gui) on cfg.port, or a free loopback port
/// when 0; one per process at a time.
std::unique_ptr<SumoSource> startTraci(const config::TrafficConfig& cfg, const SumoRun& run);

}  // namespace shm::traffic::sumo
