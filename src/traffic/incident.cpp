#include "traffic/incident.hpp"

#include "core/error.hpp"
#include "core/rng.hpp"
#include "core/seed_mix.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace shm::traffic {
namespace {

constexpr std::uint64_t kIncidentStream = 0x1DC1;
constexpr std::uint64_t kSignalStream = 0x51C7;
// The stopped vehicle is a passenger car (5 m); its front stands at least this far into its edge,
// so the whole car is on that edge.
constexpr double kFrontMin_m = 6.0;
// An exit signal's blocker stands this far into the downstream edge (or halfway on a shorter one):
// off the deck, with the queue starting right at the deck end.
constexpr double kStopLine_m = 10.0;

bool byTime(const TrafficStop& a, const TrafficStop& b) { return a.time_s != b.time_s ? a.time_s < b.time_s : a.id < b.id; }

}  // namespace

StopPlan::StopPlan(const std::vector<BridgeRoute>& routes, const std::vector<RoadEdge>& roads,
                   const config::TrafficConfig& cfg, double warmup_s, std::uint64_t seed)
    : cycle_s_(cfg.jam_cycle_s) {
  std::map<std::string, const RoadEdge*> byId;
  for (const RoadEdge& r : roads) byId[r.id] = &r;
  const auto length = [&](const std::string& edge) { return byId.count(edge) ? byId.at(edge)->length : 0.0; };

  if (cfg.incidents > 0) {
    std::vector<const BridgeRoute*> usable;
    for (const BridgeRoute& r : routes)
      if (!openLanes(r, cfg.mix).empty() && length(r.edges[r.first_bridge]) > 2.0 * kFrontMin_m) usable.push_back(&r);
    if (usable.empty())
      throw core::Error("traffic", "traffic.incidents = " + std::to_string(cfg.incidents) +
                                       " needs a bridge edge longer than " + std::to_string(int(2 * kFrontMin_m)) +
                                       " m with a lane open to the vehicle mix; the net has none");
    core::Rng rng(core::mixSeed(seed, kIncidentStream, 0));
    for (int k = 0; k < cfg.incidents; ++k) {
      const BridgeRoute& r = *usable[rng.index(usable.size())];
      const std::vector<int> lanes = openLanes(r, cfg.mix);
      TrafficStop s;
      s.id = "shm.incident" + std::to_string(k);
      s.route = r.id + ".deck";
      s.edge = r.edges[r.first_bridge];
      s.lane = lanes[rng.index(lanes.size())];
      const double len = length(s.edge);
      // On a centimetre, so the insertion position SUMO parses from text is the stop's position
      // exactly (a stop even a rounding error behind the vehicle is "not downstream").
      s.pos_m = std::round(100.0 * rng.uniform(kFrontMin_m, len - kFrontMin_m)) / 100.0;
      s.time_s = warmup_s + rng.uniform(0.0, cfg.incident_window_s);
      s.duration_s = rng.uniform(cfg.incident_min_s, cfg.incident_max_s);
      incidents_.push_back(std::move(s));
    }
    std::sort(incidents_.begin(), incidents_.end(), byTime);
  }

  if (cfg.density == config::Density::Jam && cfg.fixed_count < 0) {
    core::Rng rng(core::mixSeed(seed, kSignalStream, 0));
    for (const BridgeRoute& r : routes) {
      if (r.last_bridge + 1 >= r.edges.size()) continue;  // the corridor leaves the net at the deck end
      const std::string& exit = r.edges[r.last_bridge + 1];
      const RoadEdge* e = byId.count(exit) ? byId.at(exit) : nullptr;
      const double offset = rng.uniform(0.0, cfg.jam_cycle_s);
      if (!e) continue;
      Signal sig;
      for (int lane = 0; lane < e->lanes; ++lane) {
        if (!laneOpen(e->lane_classes, lane, cfg.mix)) continue;
        TrafficStop s;
        s.id = r.id + ".l" + std::to_string(lane);
        s.route = r.id + ".exit";
        s.edge = exit;
        s.lane = lane;
        s.pos_m = std::min(kStopLine_m, std::round(50.0 * e->length) / 100.0);
        s.time_s = offset;
        s.duration_s = cfg.jam_red_s;
        sig.lanes.push_back(std::move(s));
      }
      if (!sig.lanes.empty()) signals_.push_back(std::move(sig));
    }
  }
}

std::vector<TrafficStop> StopPlan::due(double time_s) {
  std::vector<TrafficStop> out;
  for (; next_incident_ < incidents_.size() && incidents_[next_incident_].time_s <= time_s; ++next_incident_)
    out.push_back(incidents_[next_incident_]);
  for (Signal& sig : signals_)
    for (; sig.lanes.front().time_s + double(sig.cycle) * cycle_s_ <= time_s; ++sig.cycle)
      for (const TrafficStop& lane : sig.lanes) {
        TrafficStop s = lane;
        s.time_s += double(sig.cycle) * cycle_s_;
        s.id = "shm.red" + std::to_string(sig.cycle) + "." + lane.id;
        out.push_back(std::move(s));
      }
  std::sort(out.begin(), out.end(), byTime);
  return out;
}

}  // namespace shm::traffic
