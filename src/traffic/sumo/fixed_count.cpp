#include "traffic/sumo/fixed_count.hpp"

#include "core/error.hpp"

#include <algorithm>

namespace shm::traffic::sumo {

FixedCount::FixedCount(int count, std::vector<BridgeRoute> routes) : count_(count), routes_(std::move(routes)) {
  if (count_ > 0 && routes_.empty()) throw core::Error("traffic", "fixed count: the bridge has no corridor to drive on");
}

void FixedCount::place(SumoClient& client) {
  config::VehicleMix passengers;
  passengers.passenger = 1.0;
  passengers.van = passengers.truck = passengers.bus = 0.0;
  std::map<std::pair<size_t, int>, int> perLane;
  for (int i = 0; i < count_; ++i) {
    const size_t slot = size_t(i) % routes_.size();
    const BridgeRoute& r = routes_[slot];
    const std::vector<int> open = openLanes(r, passengers);
    if (open.empty()) throw core::Error("traffic", "fixed count: no lane of " + r.edges[r.first_bridge] + " admits passenger cars");
    const int lane = open[size_t(i / int(routes_.size())) % open.size()];
    const int k = perLane[{slot, lane}]++;
    const double pos = 6.0 + 20.0 * k;  // front bumper, m from the start of the first bridge edge
    const std::string id = "shm.fixed." + std::to_string(i);
    client.addVehicle(id, r.id + ".deck", "passenger", lane, pos);
    routeOf_[id] = slot;
  }
}

void FixedCount::keep(SumoClient& client, const std::vector<VehicleState>& near, double step_s,
                      const std::function<double(const VehicleState&)>& length) {
  for (const VehicleState& v : near) {
    const auto it = routeOf_.find(v.id);
    if (it == routeOf_.end()) continue;
    const BridgeRoute& r = routes_[it->second];
    const std::string& last = r.edges[r.last_bridge];
    if (v.road != last) continue;
    if (v.lane_pos_m + 2.0 * v.speed_mps * step_s + 1.0 < edgeLength(client, last)) continue;
    const std::string& first = r.edges[r.first_bridge];
    const int lanes = client.laneCount(first);
    client.moveVehicle(v.id, first + "_" + std::to_string(std::min(v.lane, lanes - 1)), length(v) + 1.0);
  }
}

void FixedCount::check(std::size_t on_deck, const std::string& when) const {
  if (int(on_deck) == count_) return;
  throw core::Error("traffic", "fixed count " + std::to_string(count_) + ": " + std::to_string(on_deck) +
                                   " vehicles on the deck " + when + " (the bridge is too short for them)");
}

double FixedCount::edgeLength(SumoClient& client, const std::string& edge) {
  auto it = lengths_.find(edge);
  if (it == lengths_.end()) it = lengths_.emplace(edge, client.laneLength(edge + "_0")).first;
  return it->second;
}

}  // namespace shm::traffic::sumo
