#pragma once
// The seam between the SUMO source and a SUMO client library: the calls the source makes, each
// implemented once for libsumo (SUMO inside this process, libsumo_client.cpp) and once for TraCI
// (sumo / sumo-gui as a child process on a loopback port, traci_client.cpp). Net coordinates in
// m, SUMO angles in degrees, simulated time in s. Calls throw what the library throws; the
// source turns that into one-line core::Errors. This header names no SUMO type.
//
// Vehicle data goes through watch() / vehicles(), each client taking its cheapest path to the
// vehicles whose front lies near the deck (see deck_search.hpp): TraCI, where every getter is a
// socket round trip, subscribes to the context of a point of interest at the deck centre; libsumo,
// where getters are direct calls and cheaper than its subscription results (a map of shared
// results per vehicle and value), reads the vehicles on the lanes that pass the grown deck
// rectangle, plus parked ones (off their lane's list, but in a TraCI context).

#include "core/bridge.hpp"
#include "core/geometry.hpp"

#include <memory>
#include <string>
#include <vector>

namespace shm::traffic::sumo {

/// A connection from a lane to the next one.
struct LaneLink {
  std::string lane;      ///< the approached lane
  std::string internal;  ///< the junction (internal) lane in between, "" when none
};

/// One vehicle near the deck, as SUMO reports it.
struct VehicleState {
  std::string id;
  std::string type;         ///< vType id
  core::Vec2 front;         ///< front bumper centre, net coordinates, m
  double angle_deg = 0.0;   ///< SUMO heading, degrees clockwise from north
  double speed_mps = 0.0;   ///< m/s
  std::string road;         ///< edge id (DeckWatch::lane_data only)
  double lane_pos_m = 0.0;  ///< front position along the lane, m (lane_data only)
  int lane = 0;             ///< lane index on `road` (lane_data only)
};

/// The area vehicles() covers: every vehicle whose front lies within `reach_m` of the deck
/// rectangle (plus a lateral allowance, deck_search.hpp), a superset of those overlapping it.
struct DeckWatch {
  core::BridgeGeometry deck;
  double reach_m = 30.0;   ///< m, >= the diagonal of the largest vehicle type seen
  bool lane_data = false;  ///< also read road, lane position and lane index (fixed-count mode)
};

/// Length and width of a vehicle or its type, m.
struct Size {
  double length_m = 0.0;
  double width_m = 0.0;
};

class SumoClient {
public:
  virtual ~SumoClient() = default;

  /// "libsumo" or "TraCI", for messages.
  virtual const char* name() const = 0;
  /// Whether a simulation of this client's kind is open in this process.
  virtual bool running() const = 0;
  /// Starts SUMO with `cmd` (binary first, then options).
  virtual void start(const std::vector<std::string>& cmd) = 0;
  /// Reloads the running SUMO with new options (net, routes, seed, step length).
  virtual void load(const std::vector<std::string>& args) = 0;
  /// Ends the simulation; never throws (a SUMO that already ended has nothing to report).
  virtual void close() noexcept = 0;
  /// Advances `n` >= 1 steps, ending at simulated time `end_s`.
  virtual void step(long n, double end_s) = 0;

  // The loaded network.
  virtual std::vector<std::string> edgeIds() = 0;
  virtual std::string edgeParameter(const std::string& edge, const std::string& key) = 0;
  virtual int laneCount(const std::string& edge) = 0;
  virtual std::vector<std::string> laneIds() = 0;
  virtual std::vector<core::Vec2> laneShape(const std::string& lane) = 0;
  virtual double laneWidth(const std::string& lane) = 0;
  virtual double laneLength(const std::string& lane) = 0;
  /// The vClasses allowed on the lane; empty when every class is.
  virtual std::vector<std::string> laneAllowed(const std::string& lane) = 0;
  virtual std::vector<LaneLink> laneLinks(const std::string& lane) = 0;

  // Vehicle types and vehicles.
  virtual std::vector<std::string> typeIds() = 0;
  /// Throws for a type that is not listed (a vehicle-specific "type@vehicle").
  virtual Size typeSize(const std::string& type) = 0;
  virtual Size vehicleSize(const std::string& vehicle) = 0;
  /// Inserts a vehicle now on `route`, lane index `lane`, front at `pos_m`, at maximum speed.
  virtual void addVehicle(const std::string& id, const std::string& route, const std::string& type, int lane,
                          double pos_m) = 0;
  virtual void moveVehicle(const std::string& id, const std::string& lane, double pos_m) = 0;

  /// Sets (or widens) the area vehicles() reads.
  virtual void watch(const DeckWatch& area) = 0;
  /// The vehicles in the watched area after the last step, ordered by id, into `out`. Pass the
  /// vector of the last call, or an empty one: a client may reuse what it holds (libsumo keeps each
  /// vehicle's type, which SUMO never changes, instead of asking again).
  virtual void vehicles(std::vector<VehicleState>& out) = 0;

  /// Inserts a vehicle standing on `route` (whose first edge is `edge`), lane index `lane`, front
  /// at `pos_m`, and stops it there for `duration_s` (an incident or a red phase, incident.hpp);
  /// SUMO inserts it once the place is free and queues the traffic behind it.
  virtual void addStoppedVehicle(const std::string& id, const std::string& route, const std::string& edge, int lane,
                                 double pos_m, double duration_s) = 0;
};

/// libsumo: SUMO inside this process (one simulation per process).
std::unique_ptr<SumoClient> libsumoClient();

/// TraCI: starts the binary it is given on `port`, or a free loopback port when 0.
std::unique_ptr<SumoClient> traciClient(int port);

}  // namespace shm::traffic::sumo
