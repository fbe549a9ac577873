// SumoClient over libsumo: SUMO runs inside this process (no sockets, about an order of magnitude
// faster than TraCI), one simulation per process, which libsumo itself reports (isLoaded).
#include <libsumo/libsumo.h>

#include "traffic/sumo/deck_search.hpp"
#include "traffic/sumo/net_calls.hpp"
#include "traffic/sumo/sumo_client.hpp"

#include <algorithm>
#include <set>

namespace shm::traffic::sumo {
namespace {

using namespace libsumo;

// The net, type and insertion calls, written once for both libraries (net_calls.hpp).
class LibsumoClient final : public NetCalls<Edge, Lane, VehicleType, Vehicle> {
public:
  const char* name() const override { return "libsumo"; }
  bool running() const override { return Simulation::isLoaded(); }
  void start(const std::vector<std::string>& cmd) override { Simulation::start(cmd); }
  void load(const std::vector<std::string>& args) override { Simulation::load(args); }
  void close() noexcept override {
    try {
      if (Simulation::isLoaded()) Simulation::close();
    } catch (...) {
      // Closing a simulation SUMO already ended has nothing left to report.
    }
  }
  void step(long n, double) override {
    for (long i = 0; i < n; ++i) {
      Simulation::step();
      for (auto& id : Simulation::getParkingStartingVehiclesIDList()) parked_.insert(std::move(id));
      for (const auto& id : Simulation::getParkingEndingVehiclesIDList()) parked_.erase(id);
    }
  }

  void watch(const DeckWatch& area) override {
    if (lanes_.empty()) {
      for (const auto& id : Lane::getIDList()) {
        LaneGeom g;
        g.id = id;
        for (const auto& p : Lane::getShape(id).value) g.deck.push_back(area.deck.frame.toLocal({p.x, p.y}));
        g.length_m = Lane::getLength(id);
        g.half_width_m = 0.5 * Lane::getWidth(id);
        double shape = 0.0;
        for (size_t i = 1; i < g.deck.size(); ++i) shape += (g.deck[i] - g.deck[i - 1]).norm();
        if (shape > 0.0 && g.length_m > 0.0) g.pos_per_shape = g.length_m / shape;
        lanes_.push_back(std::move(g));
      }
    }
    candidates_ = candidateLanes(lanes_, area.deck, area.reach_m);
    laneData_ = area.lane_data;
  }

  void vehicles(std::vector<VehicleState>& out) override {
    out.clear();
    const auto read = [&](const std::string& id) {
      VehicleState v;
      v.id = id;
      const TraCIPosition pos = Vehicle::getPosition(id);
      v.front = {pos.x, pos.y};
      v.type = Vehicle::getTypeID(id);
      v.speed_mps = Vehicle::getSpeed(id);
      v.angle_deg = Vehicle::getAngle(id);
      if (laneData_) {
        v.road = Vehicle::getRoadID(id);
        v.lane_pos_m = Vehicle::getLanePosition(id);
        v.lane = Vehicle::getLaneIndex(id);
      }
      out.push_back(std::move(v));
    };
    for (const Candidate& c : candidates_) {
      for (const std::string& id : Lane::getLastStepVehicleIDs(c.lane)) {
        if (!c.whole) {
          const double p = Vehicle::getLanePosition(id);
          if (p < c.from_m || p > c.to_m) continue;
        }
        read(id);
      }
    }
    for (const std::string& id : parked_) read(id);
    const auto byId = [](const VehicleState& a, const VehicleState& b) { return a.id < b.id; };
    std::stable_sort(out.begin(), out.end(), byId);
    out.erase(std::unique(out.begin(), out.end(), [](const VehicleState& a, const VehicleState& b) { return a.id == b.id; }),
              out.end());
  }

private:
  std::vector<LaneGeom> lanes_;
  std::vector<Candidate> candidates_;
  std::set<std::string> parked_;
  bool laneData_ = false;
};

}  // namespace

std::unique_ptr<SumoClient> libsumoClient() { return std::make_unique<LibsumoClient>(); }

}  // namespace shm::traffic::sumo
