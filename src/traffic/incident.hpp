#pragma once
// Traffic that stands on the deck, made with SUMO's own means: vehicles stopped in their lane for a
// while, SUMO's traffic queuing behind them. Two kinds, both planned here as pure, seeded lists so
// that libsumo and TraCI place exactly the same stops (and an FCD written from either replays them):
// - incidents (traffic.incidents): a vehicle stopped in a deck lane (a breakdown, a delivery stop)
//   for a time drawn from traffic.incident_duration_s, starting within traffic.incident_window_s
//   after the warm-up, at a seeded corridor, open lane and place on the first bridge edge;
// - density jam's exit signals: at every corridor's downstream edge, just off the deck, one stopped
//   vehicle per open lane for traffic.jam_red_s of every traffic.jam_cycle_s (the red phase of a
//   signal), the cycle's offset seeded per corridor, so queues back up onto the deck from each exit
//   and leave it in waves during green.
// Times are on SUMO's clock (warm-up included), s; positions are a lane's front position, m.

#include "config/traffic.hpp"
#include "traffic/flows.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace shm::traffic {

/// A vehicle to insert standing in a lane and to keep stopped there for a while.
struct TrafficStop {
  double time_s = 0.0;      ///< SUMO time at which it is placed, s
  std::string id;           ///< vehicle id: "shm.incident<k>" or "shm.red<cycle>.<route>.l<lane>"
  std::string route;        ///< generated route it is inserted on (routesXml's "<id>.deck" or "<id>.exit")
  std::string edge;         ///< the route's first edge, where it stops
  int lane = 0;             ///< lane index on `edge`
  double pos_m = 0.0;       ///< front position on the lane, m
  double duration_s = 0.0;  ///< how long it stands, s
};

/// The stops of one simulation: its incidents and, at density jam, its exit signals.
class StopPlan {
public:
  /// `roads` gives each route edge's length and lane classes. Incidents need routes with a bridge
  /// edge; signals are set only on routes with a downstream edge (FlowSpec::exit_routes). Throws
  /// core::Error("traffic", ...) for incidents on a net without bridge corridors.
  StopPlan(const std::vector<BridgeRoute>& routes, const std::vector<RoadEdge>& roads, const config::TrafficConfig& cfg,
           double warmup_s, std::uint64_t seed);

  /// Whether the plan has any stop at all (no incidents and no jam: none).
  bool empty() const { return incidents_.empty() && signals_.empty(); }
  /// The stops placed at or before `time_s` not returned before, ordered by time, then id.
  std::vector<TrafficStop> due(double time_s);
  /// The incidents, ordered by time.
  const std::vector<TrafficStop>& incidents() const { return incidents_; }

private:
  struct Signal {
    std::vector<TrafficStop> lanes;  ///< one blocker per open exit lane, time_s of the first red
    long cycle = 0;                  ///< next red phase to place
  };
  std::vector<TrafficStop> incidents_;
  size_t next_incident_ = 0;
  std::vector<Signal> signals_;
  double cycle_s_ = 0.0;
};

}  // namespace shm::traffic
