#pragma once
// The fixed-count mode (TrafficConfig.fixed_count = N >= 0, the paper's "2 cars"): N "passenger"
// vehicles drive routes made of bridge edges only, spread over the bridge corridors and their
// lanes open to passenger cars. Before every step a vehicle that could reach the end of its last
// bridge edge within that step (lane position + 2 x speed x step + 1 m >= edge length) is moved
// back with moveTo to the first bridge edge of its route (same lane index, front at one vehicle
// length + 1 m), so no vehicle can leave the deck. The count is checked after warm-up and after
// every step; a violation raises core::Error rather than passing silently.

#include "traffic/flows.hpp"
#include "traffic/sumo/sumo_client.hpp"

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace shm::traffic::sumo {

class FixedCount {
public:
  /// `count` vehicles on `routes` (bridgeRoutes of the net; core::Error when there is none).
  FixedCount(int count, std::vector<BridgeRoute> routes);

  /// Inserts the vehicles, 20 m apart on each lane, the first front 6 m into the bridge.
  void place(SumoClient& client);
  /// Moves back every managed vehicle of `near` that could leave the deck within one step of
  /// `step_s`; `length` gives a vehicle's length, m.
  void keep(SumoClient& client, const std::vector<VehicleState>& near, double step_s,
            const std::function<double(const VehicleState&)>& length);
  /// Whether `on_deck` is the count.
  bool holds(std::size_t on_deck) const { return int(on_deck) == count_; }
  /// Throws core::Error("traffic", ...) unless `on_deck` is the count; `when` says when, for the message.
  void check(std::size_t on_deck, const std::string& when) const;

private:
  double edgeLength(SumoClient& client, const std::string& edge);

  int count_;
  std::vector<BridgeRoute> routes_;
  std::map<std::string, std::size_t> routeOf_;  ///< vehicle id -> index in routes_
  std::map<std::string, double> lengths_;       ///< edge id -> length of its lane 0, m
};

}  // namespace shm::traffic::sumo
