// SumoClient over TraCI: `sumo` or `sumo-gui` runs as a child process (sumo_process.hpp) on a
// loopback port; every call is a socket round trip, so vehicles come from one context subscription.
#include <libsumo/libtraci.h>

#include "traffic/sumo/deck_search.hpp"
#include "traffic/sumo/net_calls.hpp"
#include "traffic/sumo/sumo_client.hpp"
#include "traffic/sumo/sumo_process.hpp"

#include <chrono>
#include <csignal>
#include <memory>
#include <stdexcept>
#include <thread>

namespace shm::traffic::sumo {
namespace {

using namespace libtraci;

// The net, type and insertion calls, written once for both libraries (net_calls.hpp).
class TraciClient final : public NetCalls<Edge, Lane, VehicleType, Vehicle> {
public:
  explicit TraciClient(int port) : port_(port) {}

  const char* name() const override { return "TraCI"; }
  bool running() const override { return Simulation::isLoaded(); }
  void start(const std::vector<std::string>& cmd) override {
    // A SUMO that dies mid-run must surface as an exception from the next call, not kill this
    // process by SIGPIPE on the socket write.
    std::signal(SIGPIPE, SIG_IGN);
    const int port = port_ > 0 ? port_ : freeLoopbackPort();
    process_ = std::make_unique<SumoProcess>(cmd, port);
    // Until SUMO listens; the step watchdog bounds the wait (traffic.step_timeout_s).
    for (;;) {
      if (const auto how = process_->ended()) {
        const std::string said = process_->lastError();
        throw std::runtime_error(cmd[0] + " ended (" + *how + ") before it accepted a connection on port " +
                                 std::to_string(port) + (said.empty() ? "" : ": " + said));
      }
      try {
        Simulation::init(port, 0);
        return;
      } catch (const std::exception&) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    }
  }
  void load(const std::vector<std::string>& args) override { Simulation::load(args); }
  void close() noexcept override {
    try {
      if (Simulation::isLoaded()) Simulation::close();
    } catch (...) {
      // Closing a simulation SUMO already ended has nothing left to report.
    }
    // SUMO ends by itself once its client has gone (after writing its outputs); a hung one is killed.
    if (process_) process_->stop(5.0);
    process_.reset();
  }
  // Several steps are asked as a target time: one round trip.
  void step(long n, double end_s) override { n == 1 ? Simulation::step() : Simulation::step(end_s); }

  void watch(const DeckWatch& area) override {
    if (!poi_) {
      const core::Vec2 centre = area.deck.frame.toParent({0.5 * area.deck.length, 0.5 * area.deck.breadth});
      POI::add(kPoi, centre.x(), centre.y(), libsumo::TraCIColor(0, 0, 0, 0));
      poi_ = true;
    }
    std::vector<int> vars{libsumo::VAR_POSITION, libsumo::VAR_ANGLE, libsumo::VAR_TYPE, libsumo::VAR_SPEED};
    if (area.lane_data) vars.insert(vars.end(), {libsumo::VAR_ROAD_ID, libsumo::VAR_LANEPOSITION, libsumo::VAR_LANE_INDEX});
    POI::subscribeContext(kPoi, libsumo::CMD_GET_VEHICLE_VARIABLE, contextRadius(area.deck, area.reach_m), vars);
    laneData_ = area.lane_data;
  }

  void vehicles(std::vector<VehicleState>& out) override {
    out.clear();
    // The results are a map by vehicle id: already ordered by id.
    for (const auto& [id, res] : POI::getContextSubscriptionResults(kPoi)) {
      const auto dbl = [&res = res](int var) { return static_cast<const libsumo::TraCIDouble&>(*res.at(var)).value; };
      const auto str = [&res = res](int var) { return static_cast<const libsumo::TraCIString&>(*res.at(var)).value; };
      const auto& pos = static_cast<const libsumo::TraCIPosition&>(*res.at(libsumo::VAR_POSITION));
      VehicleState v;
      v.id = id;
      v.front = {pos.x, pos.y};
      v.angle_deg = dbl(libsumo::VAR_ANGLE);
      v.type = str(libsumo::VAR_TYPE);
      v.speed_mps = dbl(libsumo::VAR_SPEED);
      if (laneData_) {
        v.road = str(libsumo::VAR_ROAD_ID);
        v.lane_pos_m = dbl(libsumo::VAR_LANEPOSITION);
        v.lane = static_cast<const libsumo::TraCIInt&>(*res.at(libsumo::VAR_LANE_INDEX)).value;
      }
      out.push_back(std::move(v));
    }
  }

private:
  static constexpr const char* kPoi = "shm.deck";
  int port_;
  std::unique_ptr<SumoProcess> process_;
  bool poi_ = false;
  bool laneData_ = false;
};

}  // namespace

std::unique_ptr<SumoClient> traciClient(int port) { return std::make_unique<TraciClient>(port); }

}  // namespace shm::traffic::sumo
