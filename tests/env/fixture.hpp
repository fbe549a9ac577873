#pragma once
// Inline worlds for the env tests: a small rectangular deck with a small camera (20 m cells,
// 128 px frames) so an episode renders fast, and scripted traffic sources that need no SUMO.

#include "config/settings.hpp"
#include "core/bridge.hpp"
#include "deck/vehicle.hpp"
#include "detect/canny.hpp"
#include "env/inspection_env.hpp"
#include "traffic/traffic_source.hpp"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace shm::env::test {

/// A length x breadth rectangle in deck coordinates, two 3.5 m lanes along x through the middle.
inline core::BridgeGeometry rectangleDeck(double length, double breadth) {
  core::BridgeGeometry g;
  g.length = length;
  g.breadth = breadth;
  g.area = {{core::Vec2(0, 0), core::Vec2(length, 0), core::Vec2(length, breadth), core::Vec2(0, breadth)}};
  for (int i = 0; i < 2; ++i) {
    const double y = 0.5 * breadth - 1.75 + 3.5 * i;
    g.lanes.push_back({"e_" + std::to_string(i), "e", {core::Vec2(0, y), core::Vec2(length, y)}, 3.5});
  }
  return g;
}

/// Settings of the small world: 20 m footprint from 10 m up, 128 px frames, three short cracks.
inline config::Settings smallSettings() {
  config::Settings s;
  s.uav.altitude_m = 10.0;
  s.uav.scan_range_m = 20.0;
  s.uav.max_speed_mps = 20.0;  // a move takes 1 s, two whole traffic steps
  s.camera.frame_px = 128;
  s.cracks.count = 3;
  s.cracks.min_length_m = 2.0;
  s.cracks.max_length_m = 6.0;
  s.cracks.max_width_m = 0.4;
  s.cracks.min_separation_m = 2.0;
  s.env.max_steps = 400;
  return s;
}

/// Vehicles driving along x at a constant speed, evenly spaced over the lanes, entering again at
/// x = 0 when they leave at x = length: `count` vehicles on the deck at any time, all moving.
/// Vehicle i is of SUMO type types[i % size] (cars by default), sized as the type's kind.
class LaneTraffic final : public traffic::TrafficSource {
public:
  LaneTraffic(const core::BridgeGeometry& deck, int count, double speed_mps = 12.0, double step_s = 0.5,
              std::vector<std::string> types = {"passenger"})
      : length_(deck.length), breadth_(deck.breadth), count_(count), speed_(speed_mps), step_(step_s),
        types_(std::move(types)) {
    place();
  }
  void advance(double seconds) override {
    steps_ += traffic::stepsFor(seconds, step_);
    place();
  }
  double time() const override { return double(steps_) * step_; }
  const std::vector<traffic::Footprint>& footprints() const override { return now_; }
  double stepLength() const override { return step_; }

private:
  void place() {
    now_.clear();
    const int lanes = std::max(1, int(breadth_ / 4.0));
    for (int i = 0; i < count_; ++i) {
      const double lane_y = 2.0 + 4.0 * ((i * 7) % lanes);  // spread over the breadth
      const double x = std::fmod(length_ * double(i) / count_ * 0.61803 * lanes + speed_ * time(), length_);
      std::string id = "v";
      id += std::to_string(i);  // not "v" + ..., which trips GCC 12's -Wrestrict false positive
      const std::string& type = types_[size_t(i) % types_.size()];
      const deck::VehicleKind kind = deck::vehicleKind(type);
      const double len = kind == deck::VehicleKind::Car ? 4.6 : kind == deck::VehicleKind::Van ? 5.5 : 12.0;
      const double wid = kind == deck::VehicleKind::Car ? 1.9 : kind == deck::VehicleKind::Van ? 2.1 : 2.5;
      now_.push_back({id, type, core::OrientedBox{core::Vec2(x, lane_y), len, wid, 0.0}, speed_});
    }
  }
  double length_, breadth_;
  int count_;
  double speed_, step_;
  std::vector<std::string> types_;
  long steps_ = 0;
  std::vector<traffic::Footprint> now_;
};

/// One truck (a 12 m x 8 m box unless sized) parked over `where` from time 0 until `leave_s`, then gone.
class ParkedTraffic final : public traffic::TrafficSource {
public:
  ParkedTraffic(const core::Vec2& where, double leave_s, double length_m = 12.0, double width_m = 8.0)
      : box_{where, length_m, width_m, 0.0}, leave_(leave_s) {
    place();
  }
  void advance(double seconds) override {
    steps_ += traffic::stepsFor(seconds, step_);
    place();
  }
  double time() const override { return double(steps_) * step_; }
  const std::vector<traffic::Footprint>& footprints() const override { return now_; }
  double stepLength() const override { return step_; }

private:
  void place() {
    now_.clear();
    if (time() < leave_) now_.push_back({"parked", "truck", box_, 0.0});
  }
  core::OrientedBox box_;
  double leave_, step_ = 0.5;
  long steps_ = 0;
  std::vector<traffic::Footprint> now_;
};

/// A factory of empty roads with 0.5 s steps.
inline TrafficFactory noTraffic() {
  return [](std::uint64_t) { return std::make_unique<traffic::NoTraffic>(0.5); };
}

/// A factory of LaneTraffic with `count` vehicles on `deck`.
inline TrafficFactory laneTraffic(const core::BridgeGeometry& deck, int count) {
  return [deck, count](std::uint64_t) { return std::make_unique<LaneTraffic>(deck, count); };
}

/// A factory of LaneTraffic with `count` vehicles of the four kinds in turn (car, van, truck, bus).
inline TrafficFactory mixedTraffic(const core::BridgeGeometry& deck, int count) {
  return [deck, count](std::uint64_t) {
    return std::make_unique<LaneTraffic>(deck, count, 12.0, 0.5, std::vector<std::string>{"passenger", "van", "truck", "bus"});
  };
}

/// Canny with the project's defaults.
inline std::shared_ptr<const detect::Detector> canny() {
  return std::make_shared<detect::CannyDetector>(config::CannyConfig{});
}

}  // namespace shm::env::test
