#pragma once
// The SUMO source written once for both client libraries. Included only by libsumo_source.cpp and
// traci_source.cpp after <libsumo/libsumo.h> or <libsumo/libtraci.h>; `Api` bundles that
// library's classes (Simulation, Edge, Lane, Vehicle, VehicleType, POI). Everything is in an
// unnamed namespace so each client library gets its own copy.

#include "core/error.hpp"
#include "traffic/bridge_geometry.hpp"
#include "traffic/fcd_replay.hpp"
#include "traffic/flows.hpp"
#include "traffic/net_file.hpp"
#include "traffic/sumo/sumo_source.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace shm::traffic::sumo {
namespace {

/// Options that keep SUMO's console quiet; real errors still come back as exceptions.
const std::vector<std::string> kQuiet = {"--no-step-log", "--no-warnings", "--duration-log.disable"};

std::string firstLine(const std::string& s) {
  std::string t = s.substr(0, s.find('\n'));
  // libsumo prefixes process errors ("Process Error", "Error: "); keep SUMO's own text.
  for (const char* prefix : {"Process Error", "Error: "})
    if (t.rfind(prefix, 0) == 0) t = t.substr(std::string(prefix).size());
  return t;
}

std::string laneEdge(const std::string& lane) { return lane.substr(0, lane.rfind('_')); }

std::string num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

/// A temporary folder removed with its contents when the owner goes.
class TempDir {
public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "shm-traffic-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw core::Error("traffic", "cannot create a temporary folder in " + tmpl);
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

private:
  std::filesystem::path path_;
};

/// Reads the bridge from the network SUMO has loaded.
template <class Api>
BridgeNet readLoadedNet(const std::string& net, const std::vector<NetEdge>& edges,
                        const std::vector<std::string>& explicitEdges, double shoulder_m) {
  std::set<std::string> ids;
  for (const auto& id : Api::Edge::getIDList())
    if (!id.empty() && id[0] != ':') ids.insert(id);
  BridgeNet out;
  if (!explicitEdges.empty()) {
    for (const auto& id : explicitEdges)
      if (!ids.count(id)) throw core::Error("net", "bridge edge '" + id + "' is not in " + net);
    out.bridge_edges = explicitEdges;
  } else {
    // libsumo 1.15 has no edge type getter: the type comes from the net file, the parameter from SUMO.
    for (const auto& e : edges)
      if (ids.count(e.id) && (e.type == "bridge" || Api::Edge::getParameter(e.id, "bridge") == "true"))
        out.bridge_edges.push_back(e.id);
    if (out.bridge_edges.empty()) out.bridge_edges.assign(ids.begin(), ids.end());
  }
  std::sort(out.bridge_edges.begin(), out.bridge_edges.end());
  out.bridge_edges.erase(std::unique(out.bridge_edges.begin(), out.bridge_edges.end()), out.bridge_edges.end());
  const std::set<std::string> onBridge(out.bridge_edges.begin(), out.bridge_edges.end());

  std::vector<core::LaneShape> lanes;
  const auto addLane = [&](const std::string& lane) {
    core::LaneShape l;
    l.id = lane;
    l.edge = laneEdge(lane);
    for (const auto& p : Api::Lane::getShape(lane).value) l.shape.push_back({p.x, p.y});
    l.width = Api::Lane::getWidth(lane);
    lanes.push_back(std::move(l));
  };
  for (const auto& e : edges) {
    if (!ids.count(e.id)) continue;
    RoadEdge r;
    r.id = e.id;
    r.from = e.from;
    r.to = e.to;
    r.lanes = Api::Edge::getLaneNumber(e.id);
    r.length = Api::Lane::getLength(e.id + "_0");
    std::set<std::string> succ;
    for (int i = 0; i < r.lanes; ++i) {
      const std::string lane = e.id + "_" + std::to_string(i);
      const bool bridgeLane = onBridge.count(e.id) > 0;
      if (bridgeLane) addLane(lane);
      for (const auto& link : Api::Lane::getLinks(lane)) {
        const std::string to = laneEdge(link.approachedLane);
        succ.insert(to);
        // Junction lanes between two bridge edges are deck too, so the deck has no gaps there.
        if (bridgeLane && onBridge.count(to)) {
          std::string internal = link.approachedInternal;
          for (int hops = 0; !internal.empty() && hops < 8; ++hops) {
            addLane(internal);
            std::string next;
            for (const auto& l2 : Api::Lane::getLinks(internal))
              if (!l2.approachedInternal.empty()) next = l2.approachedInternal;
            internal = next;
          }
        }
      }
    }
    r.successors.assign(succ.begin(), succ.end());
    out.roads.push_back(std::move(r));
  }
  out.geometry = bridgeGeometry(std::move(lanes), shoulder_m);
  return out;
}

/// Runs `fn`, turning SUMO's exceptions into one-line core::Errors.
template <class Fn>
auto sumoCall(const std::string& what, Fn&& fn) {
  try {
    return fn();
  } catch (const core::Error&) {
    throw;
  } catch (const std::exception& e) {
    throw core::Error("traffic", what + ": " + firstLine(e.what()));
  }
}

template <class Api>
class SumoSourceImpl final : public SumoSource {
public:
  SumoSourceImpl(const config::TrafficConfig& cfg, const SumoRun& run, const std::string& binary)
      : step_(cfg.step_length_s), fixed_(cfg.fixed_count) {
    if (!(step_ > 0.0)) throw core::Error("traffic", "step length must be > 0 s");
    if (active_) throw core::Error("traffic", "a SUMO simulation is already running in this process (one at a time)");
    try {
      init(cfg, run, binary);
    } catch (...) {
      close();
      throw;
    }
    active_ = true;
  }

  ~SumoSourceImpl() override {
    close();
    active_ = false;
  }

  void advance(double seconds) override {
    run_(stepsFor(seconds, step_));
    if (fixed_ >= 0) checkFixed("at t = " + num(time()) + " s");  // no message to format per step otherwise
  }
  double time() const override { return double(steps_ - warmupSteps_) * step_; }
  const std::vector<Footprint>& footprints() const override { return footprints_; }
  double stepLength() const override { return step_; }
  const core::BridgeGeometry& geometry() const override { return geometry_; }

private:
  static constexpr const char* kPoi = "shm.deck";
  static inline bool active_ = false;  ///< libsumo holds one simulation per process; so do we
  static constexpr double kLateral = 5.0;  ///< m, lateral offset allowance of a front position (TraCI; libsumo: half lane width)

  struct Managed {
    std::string road;
    double pos = 0, speed = 0, length = 0;
    int lane = 0;
  };

  void close() {
    if (!open_) return;
    open_ = false;
    try {
      Api::Simulation::close();
    } catch (...) {
      // Closing a simulation SUMO already ended has nothing left to report.
    }
  }

  void init(const config::TrafficConfig& cfg, const SumoRun& run, const std::string& binary) {
    const std::vector<NetEdge> edges = readNetEdges(run.net);
    std::vector<std::string> cmd{binary, "-n", run.net};
    cmd.insert(cmd.end(), kQuiet.begin(), kQuiet.end());
    sumoCall("SUMO could not load " + run.net, [&] {
      if constexpr (Api::traci) Api::Simulation::start(cmd, cfg.port > 0 ? cfg.port : -1, 20);
      else Api::Simulation::start(cmd);
      return 0;
    });
    open_ = true;
    const BridgeNet net = sumoCall("reading " + run.net, [&] { return readLoadedNet<Api>(run.net, edges, cfg.bridge_edges, cfg.shoulder_m); });
    geometry_ = net.geometry;

    std::vector<std::string> routeFiles = run.route_files;
    if (fixed_ >= 0 || routeFiles.empty()) {
      routes_ = bridgeRoutes(net.roads, net.bridge_edges);
      FlowSpec spec;
      spec.vph_per_lane = fixed_ >= 0 ? 0.0 : cfg.flow_per_lane_vph[size_t(cfg.density)];
      spec.mix = cfg.mix;
      spec.max_speed_mps = cfg.max_speed_mps;
      routeFiles = {tmp_.file("bridge.rou.xml")};
      writeRoutes(routeFiles[0], routes_, spec);
    }
    std::string joined;
    for (const auto& f : routeFiles) joined += (joined.empty() ? "" : ",") + f;
    std::vector<std::string> args{"-n", run.net, "-r", joined, "--step-length", num(step_),
                                  "--seed", std::to_string(run.seed % 2147483648ULL), "--begin", "0"};
    args.insert(args.end(), kQuiet.begin(), kQuiet.end());
    if (!cfg.fcd_output.empty()) args.insert(args.end(), {"--fcd-output", cfg.fcd_output, "--precision", "6"});
    if (fixed_ >= 0) args.insert(args.end(), {"--collision.action", "none", "--time-to-teleport", "-1"});
    sumoCall("SUMO could not load the routes", [&] {
      Api::Simulation::load(args);
      return 0;
    });
    if (!cfg.fcd_output.empty()) writeSizes(vehicleSizesPath(cfg.fcd_output));

    sumoCall("SUMO subscription", [&] {
      if constexpr (Api::traci) {
        const core::Vec2 centre = geometry_.frame.toParent({0.5 * geometry_.length, 0.5 * geometry_.breadth});
        Api::POI::add(kPoi, centre.x(), centre.y(), libsumo::TraCIColor(0, 0, 0, 0));
      } else {
        readLaneShapes();
      }
      widenSearch();
      return 0;
    });
    if (fixed_ > 0) placeFixed();
    warmupSteps_ = std::lround(cfg.warmup_s / step_);
    if (warmupSteps_ > 0) run_(warmupSteps_);
    else refresh();
    checkFixed("after warm-up");
  }

  void writeSizes(const std::string& path) {
    std::map<std::string, VehicleSize> sizes;
    for (const auto& t : Api::VehicleType::getIDList())
      sizes[t] = {Api::VehicleType::getLength(t), Api::VehicleType::getWidth(t)};
    writeVehicleSizes(path, sizes);
  }

  // Spreads the fixed-count vehicles over corridors and lanes, 1 m + a gap apart on each lane.
  void placeFixed() {
    if (routes_.empty()) throw core::Error("traffic", "fixed count: the bridge has no corridor to drive on");
    std::map<std::pair<size_t, int>, int> perLane;
    for (int i = 0; i < fixed_; ++i) {
      const size_t slot = size_t(i) % routes_.size();
      const BridgeRoute& r = routes_[slot];
      const int lane = (i / int(routes_.size())) % r.lanes;
      const int k = perLane[{slot, lane}]++;
      const double pos = 6.0 + 20.0 * k;  // front bumper, m from the start of the first bridge edge
      const std::string id = "shm.fixed." + std::to_string(i);
      sumoCall("fixed count", [&] {
        Api::Vehicle::add(id, r.id + ".deck", "passenger", "now", std::to_string(lane), num(pos), "max");
        return 0;
      });
      managedRoute_[id] = slot;
    }
  }

  // Keeps every managed vehicle on the deck during the next step (see the header).
  void keepFixed() {
    for (const auto& [id, m] : managed_) {
      const auto it = managedRoute_.find(id);
      if (it == managedRoute_.end()) continue;
      const BridgeRoute& r = routes_[it->second];
      const std::string& last = r.edges[r.last_bridge];
      if (m.road != last) continue;
      if (m.pos + 2.0 * m.speed * step_ + 1.0 < lastLength(last)) continue;
      const std::string& first = r.edges[r.first_bridge];
      const int lanes = Api::Edge::getLaneNumber(first);
      Api::Vehicle::moveTo(id, first + "_" + std::to_string(std::min(m.lane, lanes - 1)), m.length + 1.0);
    }
  }

  double lastLength(const std::string& edge) {
    auto it = lengths_.find(edge);
    if (it == lengths_.end()) it = lengths_.emplace(edge, Api::Lane::getLength(edge + "_0")).first;
    return it->second;
  }

  void checkFixed(const std::string& when) const {
    if (fixed_ < 0 || int(footprints_.size()) == fixed_) return;
    throw core::Error("traffic", "fixed count " + std::to_string(fixed_) + ": " + std::to_string(footprints_.size()) +
                                     " vehicles on the deck " + when + " (the bridge is too short for them)");
  }

  void run_(long n) {
    sumoCall("SUMO step", [&] {
      if (fixed_ >= 0) {
        for (long i = 0; i < n; ++i) {
          keepFixed();
          step();
          refresh();
        }
      } else if constexpr (Api::traci) {
        steps_ += n;
        Api::Simulation::step(double(steps_) * step_);
        refresh();
      } else {
        for (long i = 0; i < n; ++i) step();
        refresh();
      }
      return 0;
    });
  }

  void step() {
    Api::Simulation::step();
    ++steps_;
    if constexpr (!Api::traci) trackParking();
  }

  // ---- vehicle data ----------------------------------------------------------------------------
  //
  // A vehicle's footprint lies within reach_ of its reported front position (reach_ >= the
  // diagonal of the largest type seen, and >= 30 m), so every vehicle overlapping the deck has its
  // front inside the deck rectangle grown by reach_ (plus half a lane width for lateral offsets).
  // TraCI: one context subscription on a POI at the deck centre whose radius covers that grown
  // rectangle. libsumo: the lanes (internal ones too) whose shape passes through the grown
  // rectangle, with the span of lane positions that does, read once; per step the vehicles on
  // those lanes plus the parked ones. Both then keep the footprints that overlap the deck, so both
  // give the same vehicles, ordered by id.

  struct TypeSize {
    double length = 0, width = 0;
  };

  /// A lane whose vehicles may overlap the deck: those with lane position in [from, to].
  struct Candidate {
    std::string lane;
    double from = 0, to = 0;
    bool whole = true;  ///< every position on the lane qualifies
  };

  struct LaneGeom {
    std::string id;
    std::vector<core::Vec2> deck;  ///< shape in deck coordinates
    double posPerShape = 1.0;      ///< lane position per m along the shape
    double length = 0.0, halfWidth = 0.0;
  };

  void readLaneShapes() {
    for (const auto& id : Api::Lane::getIDList()) {
      LaneGeom g;
      g.id = id;
      for (const auto& p : Api::Lane::getShape(id).value) g.deck.push_back(geometry_.frame.toLocal({p.x, p.y}));
      g.length = Api::Lane::getLength(id);
      g.halfWidth = 0.5 * Api::Lane::getWidth(id);
      double shape = 0.0;
      for (size_t i = 1; i < g.deck.size(); ++i) shape += (g.deck[i] - g.deck[i - 1]).norm();
      if (shape > 0.0 && g.length > 0.0) g.posPerShape = g.length / shape;
      lanes_.push_back(std::move(g));
    }
  }

  /// Sets up the search for the current reach_: the subscription (TraCI) or the candidate lanes.
  void widenSearch() {
    if constexpr (Api::traci) {
      const double grow = reach_ + kLateral;
      const double radius = std::hypot(0.5 * geometry_.length + grow, 0.5 * geometry_.breadth + grow);
      std::vector<int> vars{libsumo::VAR_POSITION, libsumo::VAR_ANGLE, libsumo::VAR_TYPE, libsumo::VAR_SPEED};
      if (fixed_ >= 0) vars.insert(vars.end(), {libsumo::VAR_ROAD_ID, libsumo::VAR_LANEPOSITION, libsumo::VAR_LANE_INDEX});
      Api::POI::subscribeContext(kPoi, libsumo::CMD_GET_VEHICLE_VARIABLE, radius, vars);
    } else {
      candidates_.clear();
      for (const LaneGeom& g : lanes_) {
        const double m = reach_ + g.halfWidth;
        const double x0 = -m, y0 = -m, x1 = geometry_.length + m, y1 = geometry_.breadth + m;
        double lo = 1e300, hi = -1e300, along = 0.0;
        const auto inside = [&](const core::Vec2& p) { return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1; };
        if (g.deck.size() == 1 && inside(g.deck[0])) lo = hi = 0.0;
        for (size_t i = 1; i < g.deck.size(); ++i) {
          // Liang-Barsky: the part of segment a-b inside the grown rectangle.
          const core::Vec2 a = g.deck[i - 1], d = g.deck[i] - a;
          const double len = d.norm();
          double t0 = 0.0, t1 = 1.0;
          bool hit = true;
          for (const auto& [p, q] : {std::pair{-d.x(), a.x() - x0}, std::pair{d.x(), x1 - a.x()},
                                     std::pair{-d.y(), a.y() - y0}, std::pair{d.y(), y1 - a.y()}}) {
            if (p == 0.0) {
              if (q < 0.0) hit = false;
            } else if (p < 0.0) {
              t0 = std::max(t0, q / p);
            } else {
              t1 = std::min(t1, q / p);
            }
          }
          if (hit && t0 <= t1) {
            lo = std::min(lo, along + t0 * len);
            hi = std::max(hi, along + t1 * len);
          }
          along += len;
        }
        if (lo > hi) continue;
        Candidate c;
        c.lane = g.id;
        c.from = lo * g.posPerShape - 1.0;
        c.to = hi * g.posPerShape + 1.0;
        c.whole = c.from <= 0.0 && c.to >= g.length;
        candidates_.push_back(std::move(c));
      }
    }
  }

  /// Length and width of a vehicle type, read once per type. A type longer than the current
  /// reach widens the search from the next step on (both clients alike).
  const TypeSize& sizeOf(const std::string& type, const std::string& vehicle) {
    auto it = sizes_.find(type);
    if (it != sizes_.end()) return it->second;
    TypeSize t;
    try {
      t = {Api::VehicleType::getLength(type), Api::VehicleType::getWidth(type)};
    } catch (const std::exception&) {
      // A vehicle-specific type ("type@vehicle") is not listed with the types; its id is unique.
      t = {Api::Vehicle::getLength(vehicle), Api::Vehicle::getWidth(vehicle)};
    }
    const double needed = std::hypot(t.length, t.width) + 2.0;
    if (needed > reach_) {
      reach_ = needed;
      widen_ = true;
    }
    return sizes_.emplace(type, t).first->second;
  }

  /// Adds a vehicle's footprint if it overlaps the deck.
  void add(const std::string& id, double x, double y, double angle, const std::string& type, double speed) {
    const TypeSize& size = sizeOf(type, id);
    Footprint f;
    f.box = footprintFromSumo(x, y, angle, size.length, size.width, geometry_.frame);
    if (!overlapsDeck(f.box, geometry_)) return;
    f.id = id;
    f.type = type;
    f.speed_mps = speed;
    footprints_.push_back(std::move(f));
  }

  void refresh() {
    footprints_.clear();
    managed_.clear();
    if constexpr (Api::traci) {
      for (const auto& [id, res] : Api::POI::getContextSubscriptionResults(kPoi)) {
        const auto& pos = static_cast<const libsumo::TraCIPosition&>(*res.at(libsumo::VAR_POSITION));
        const auto dbl = [&res = res](int var) { return static_cast<const libsumo::TraCIDouble&>(*res.at(var)).value; };
        const std::string& type = static_cast<const libsumo::TraCIString&>(*res.at(libsumo::VAR_TYPE)).value;
        const double speed = dbl(libsumo::VAR_SPEED);
        add(id, pos.x, pos.y, dbl(libsumo::VAR_ANGLE), type, speed);
        if (fixed_ >= 0) {
          Managed& m = managed_[id];
          m.road = static_cast<const libsumo::TraCIString&>(*res.at(libsumo::VAR_ROAD_ID)).value;
          m.pos = dbl(libsumo::VAR_LANEPOSITION);
          m.lane = static_cast<const libsumo::TraCIInt&>(*res.at(libsumo::VAR_LANE_INDEX)).value;
          m.speed = speed;
          m.length = sizeOf(type, id).length;
        }
      }
    } else {
      // libsumo getters are plain function calls into the simulation in this process, cheaper
      // than the subscription machinery (a map of shared results per vehicle and value per step).
      const auto read = [&](const std::string& id) {
        const libsumo::TraCIPosition pos = Api::Vehicle::getPosition(id);
        const std::string type = Api::Vehicle::getTypeID(id);
        const double speed = Api::Vehicle::getSpeed(id);
        add(id, pos.x, pos.y, Api::Vehicle::getAngle(id), type, speed);
        if (fixed_ >= 0) {
          Managed& m = managed_[id];
          m.road = Api::Vehicle::getRoadID(id);
          m.pos = Api::Vehicle::getLanePosition(id);
          m.lane = Api::Vehicle::getLaneIndex(id);
          m.speed = speed;
          m.length = sizeOf(type, id).length;
        }
      };
      for (const Candidate& c : candidates_) {
        for (const std::string& id : Api::Lane::getLastStepVehicleIDs(c.lane)) {
          if (!c.whole) {
            const double p = Api::Vehicle::getLanePosition(id);
            if (p < c.from || p > c.to) continue;
          }
          read(id);
        }
      }
      for (const std::string& id : parked_) read(id);
      std::sort(footprints_.begin(), footprints_.end(), [](const Footprint& a, const Footprint& b) { return a.id < b.id; });
      footprints_.erase(std::unique(footprints_.begin(), footprints_.end(),
                                    [](const Footprint& a, const Footprint& b) { return a.id == b.id; }),
                        footprints_.end());
    }
    if (widen_) {
      widen_ = false;
      widenSearch();
    }
  }

  // Parked vehicles are off their lane's vehicle list; the TraCI context includes them, so do we.
  void trackParking() {
    for (auto& id : Api::Simulation::getParkingStartingVehiclesIDList()) parked_.insert(std::move(id));
    for (const auto& id : Api::Simulation::getParkingEndingVehiclesIDList()) parked_.erase(id);
  }

  TempDir tmp_;
  double step_;
  int fixed_;
  bool open_ = false;
  core::BridgeGeometry geometry_;
  std::vector<BridgeRoute> routes_;
  long steps_ = 0;
  long warmupSteps_ = 0;
  std::vector<Footprint> footprints_;
  std::map<std::string, Managed> managed_;
  std::map<std::string, size_t> managedRoute_;
  std::map<std::string, double> lengths_;
  double reach_ = 30.0;  ///< m, see "vehicle data"
  bool widen_ = false;
  std::map<std::string, TypeSize> sizes_;
  std::vector<LaneGeom> lanes_;         // libsumo only
  std::vector<Candidate> candidates_;   // libsumo only
  std::set<std::string> parked_;        // libsumo only
};

}  // namespace
}  // namespace shm::traffic::sumo
