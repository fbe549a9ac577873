#pragma once
// SUMO as a TrafficSource: embedded (libsumo, in this process) or over TraCI (sumo / sumo-gui as a
// separate process on a free loopback port, driven through libtraci). Both run the same code on
// the same arguments, so for one seed they give the same vehicles. This header names no SUMO type;
// the SUMO headers are included only by this folder's .cpp files.
//
// Vehicle data per step comes from the client's deck watch (sumo_client.hpp, deck_search.hpp);
// length and width from the vehicle type, read once per type; the source keeps the footprints that
// overlap the deck area, ordered by id, so for one seed both clients give the same footprints.
// Fixed-count mode: fixed_count.hpp. Collisions are ignored there (--collision.action none) and
// teleports disabled (--time-to-teleport -1), so SUMO never removes a managed vehicle.

#include "config/traffic.hpp"
#include "core/bridge.hpp"
#include "traffic/traffic_source.hpp"

#include <memory>

namespace shm::traffic::sumo {

/// Wall time a source spent over its life, warm-up included, s (for the benchmark's split).
struct SourceTimes {
  double step_s = 0.0;  ///< SumoClient::step: SUMO's own simulation steps
  double read_s = 0.0;  ///< vehicle data from SUMO and their footprints
};

class SumoSource : public TrafficSource {
public:
  /// The deck as read from the net SUMO runs.
  virtual const core::BridgeGeometry& geometry() const = 0;
  /// Where the time went so far.
  virtual const SourceTimes& times() const = 0;
};

/// Embedded libsumo source; one per process at a time (core::Error otherwise).
std::unique_ptr<SumoSource> startEmbedded(const config::TrafficConfig& cfg, const TrafficRun& run);

/// TraCI source: starts `sumo` (or `sumo-gui` when cfg.gui) on cfg.port, or a free loopback port
/// when 0; one per process at a time.
std::unique_ptr<SumoSource> startTraci(const config::TrafficConfig& cfg, const TrafficRun& run);

}  // namespace shm::traffic::sumo
