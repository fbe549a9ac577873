// SumoClient over libsumo: SUMO runs inside this process (no sockets, about an order of magnitude
// faster than TraCI), one simulation per process, which libsumo itself reports (isLoaded).
#include <libsumo/libsumo.h>

#include "core/stderr_capture.hpp"
#include "traffic/sumo/deck_search.hpp"
#include "traffic/sumo/net_calls.hpp"
#include "traffic/sumo/sumo_call.hpp"
#include "traffic/sumo/sumo_client.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <stdexcept>

namespace shm::traffic::sumo {
namespace {

using namespace libsumo;

// The net, type and insertion calls, written once for both libraries (net_calls.hpp).
class LibsumoClient final : public NetCalls<Edge, Lane, VehicleType, Vehicle> {
public:
  const char* name() const override { return "libsumo"; }
  bool running() const override { return Simulation::isLoaded(); }
  void start(const std::vector<std::string>& cmd) override { quietly([&] { Simulation::start(cmd); }); }
  void load(const std::vector<std::string>& args) override { quietly([&] { Simulation::load(args); }); }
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

  // The ids first, sorted, then one read per vehicle into the slots of the last read (their strings
  // keep their buffers); a vehicle's type never changes, so it is carried over from the last read by
  // a merge of the two sorted id lists instead of asked again.
  void vehicles(std::vector<VehicleState>& out) override {
    ids_.clear();
    for (const Candidate& c : candidates_) {
      for (std::string& id : Lane::getLastStepVehicleIDs(c.lane)) {
        if (!c.whole) {
          const double p = Vehicle::getLanePosition(id);
          if (p < c.from_m || p > c.to_m) continue;
        }
        ids_.push_back(std::move(id));
      }
    }
    ids_.insert(ids_.end(), parked_.begin(), parked_.end());
    std::sort(ids_.begin(), ids_.end());
    ids_.erase(std::unique(ids_.begin(), ids_.end()), ids_.end());

    types_.resize(ids_.size());
    size_t last = 0;
    for (size_t i = 0; i < ids_.size(); ++i) {
      while (last < out.size() && out[last].id < ids_[i]) ++last;
      if (last < out.size() && out[last].id == ids_[i]) types_[i].swap(out[last].type);
      else types_[i] = Vehicle::getTypeID(ids_[i]);
    }
    out.resize(ids_.size());
    for (size_t i = 0; i < ids_.size(); ++i) {
      VehicleState& v = out[i];
      const std::string& id = ids_[i];
      v.id = id;
      v.type.swap(types_[i]);
      const TraCIPosition pos = Vehicle::getPosition(id);
      v.front = {pos.x, pos.y};
      v.speed_mps = Vehicle::getSpeed(id);
      v.angle_deg = Vehicle::getAngle(id);
      if (laneData_) {
        v.road = Vehicle::getRoadID(id);
        v.lane_pos_m = Vehicle::getLanePosition(id);
        v.lane = Vehicle::getLaneIndex(id);
      }
    }
  }

private:
  // SUMO prints its loading errors itself (Xerces' XML errors one line each) before it throws: they
  // are caught and folded into the exception's one line. On success what it printed (warnings the
  // quiet options let through) goes on to stderr as it would have.
  template <class Fn>
  static void quietly(Fn&& fn) {
    core::StderrCapture capture;
    try {
      fn();
    } catch (const std::exception& e) {
      const std::string said = core::foldLines(capture.finish());
      const std::string first = firstLine(e.what());
      if (said.empty() || said.find(first) != std::string::npos) throw std::runtime_error(said.empty() ? first : said);
      throw std::runtime_error(first + " (SUMO: " + said + ")");
    }
    const std::string said = capture.finish();
    std::fputs(said.c_str(), stderr);
  }

  std::vector<LaneGeom> lanes_;
  std::vector<Candidate> candidates_;
  std::set<std::string> parked_;
  bool laneData_ = false;
  std::vector<std::string> ids_;    ///< this read's vehicle ids, sorted
  std::vector<std::string> types_;  ///< their types, by the index of ids_
};

}  // namespace

std::unique_ptr<SumoClient> libsumoClient() { return std::make_unique<LibsumoClient>(); }

}  // namespace shm::traffic::sumo
