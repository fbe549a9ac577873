#pragma once
// The SumoClient calls on the loaded network, vehicle types and vehicle insertion, which libsumo
// and TraCI spell alike (libsumo:: and libtraci:: have the same classes and signatures): written
// once here, instantiated once in each client's .cpp with its library's Edge, Lane, VehicleType and
// Vehicle classes. Names no SUMO type itself; net coordinates in m.

#include "core/number_text.hpp"
#include "traffic/sumo/sumo_client.hpp"

namespace shm::traffic::sumo {

template <typename Edge, typename Lane, typename VehicleType, typename Vehicle>
class NetCalls : public SumoClient {
public:
  std::vector<std::string> edgeIds() override { return Edge::getIDList(); }
  std::string edgeParameter(const std::string& edge, const std::string& key) override {
    return Edge::getParameter(edge, key);
  }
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
  Size typeSize(const std::string& type) override {
    return {VehicleType::getLength(type), VehicleType::getWidth(type)};
  }
  Size vehicleSize(const std::string& id) override { return {Vehicle::getLength(id), Vehicle::getWidth(id)}; }
  void addVehicle(const std::string& id, const std::string& route, const std::string& type, int lane, double pos_m) override {
    Vehicle::add(id, route, type, "now", std::to_string(lane), core::significant(pos_m, 12), "max");
  }
  void moveVehicle(const std::string& id, const std::string& lane, double pos_m) override {
    Vehicle::moveTo(id, lane, pos_m);
  }
  void addStoppedVehicle(const std::string& id, const std::string& route, const std::string& edge, int lane,
                         double pos_m, double duration_s) override {
    Vehicle::add(id, route, "passenger", "now", std::to_string(lane), core::significant(pos_m, 12), "0");
    Vehicle::setStop(id, edge, pos_m, lane, duration_s);
  }
};

}  // namespace shm::traffic::sumo
