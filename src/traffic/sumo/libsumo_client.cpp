// SumoClient over libsumo: SUMO runs inside this process (no sockets, about an order of magnitude
// faster than TraCI), one simulation per process, which libsumo itself reports (isLoaded).
#include <libsumo/libsumo.h>

#include "core/number_text.hpp"
#include "traffic/sumo/deck_search.hpp"
#include "traffic/sumo/sumo_client.hpp"

#include <algorithm>
#include <set>

namespace shm::traffic::sumo {
namespace {

using namespace libsumo;

class LibsumoClient final : public SumoClient {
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

  std::vector<std::string> edgeIds() override { return Edge::getIDList(); }
  std::string edgeParameter(const std::string& edge, const std::string& key) override { return Edge::getParameter(edge, key); }
  int laneCount(const std::string& edge) override { return Edge::getLaneNumber(edge); }
  std::vector<std::string> laneIds() override { return Lane::getIDList(); }
  std::vector<core::Vec2> laneShape(const std::string& lane) override {
    std::vector<core::Vec2> out;
    for (const auto& p : Lane::getShape(lane).value) out.push_back({p.x, p.y});
    return out;
  }
  double laneWidth(const std::string& lane) override { return Lane::getWidth(lane); }
  double laneLength(const std::string& lane) override { return Lane::getLength(lane); }
  std::vector<std::string> laneAllowed(const std::string& lane) override { return Lane::getAllowed(lane); }
  std::vector<LaneLink> laneLinks(const std::string& lane) override {
    std::vector<LaneLink> out;
    for (const auto& l : Lane::getLinks(lane)) out.push_back({l.approachedLane, l.approachedInternal});
    return out;
  }

  std::vector<std::string> typeIds() override { return VehicleType::getIDList(); }
  Size typeSize(const std::string& type) override { return {VehicleType::getLength(type), VehicleType::getWidth(type)}; }
  Size vehicleSize(const std::string& id) override { return {Vehicle::getLength(id), Vehicle::getWidth(id)}; }
  void addVehicle(const std::string& id, const std::string& route, const std::string& type, int lane, double pos_m) override {
    Vehicle::add(id, route, type, "now", std::to_string(lane), core::significant(pos_m, 12), "max");
  }
  void moveVehicle(const std::string& id, const std::string& lane, double pos_m) override { Vehicle::moveTo(id, lane, pos_m); }
  void addStoppedVehicle(const std::string& id, const std::string& route, const std::string& edge, int lane,
                         double pos_m, double duration_s) override {
    Vehicle::add(id, route, "passenger", "now", std::to_string(lane), core::significant(pos_m, 12), "0");
    Vehicle::setStop(id, edge, pos_m, lane, duration_s);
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
