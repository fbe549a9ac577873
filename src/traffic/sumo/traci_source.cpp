// SUMO over TraCI: libtraci starts `sumo` or `sumo-gui` as a separate process on a loopback port.
// Same source code as the embedded one (sumo_impl.hpp), so the same seed gives the same vehicles.
#include <libsumo/libtraci.h>

#include "traffic/sumo/sumo_impl.hpp"

#include <iostream>

namespace shm::traffic::sumo {

namespace {
struct Traci {
  using Simulation = libtraci::Simulation;
  using Edge = libtraci::Edge;
  using Lane = libtraci::Lane;
  using Vehicle = libtraci::Vehicle;
  using VehicleType = libtraci::VehicleType;
  using POI = libtraci::POI;
  static constexpr bool traci = true;
};

// libtraci prints "Could not connect ... Retrying" on stdout while SUMO opens its port; that is
// expected start-up, not something to show the user.
class MuteStdout {
public:
  MuteStdout() : old_(std::cout.rdstate()) { std::cout.setstate(std::ios::failbit); }
  ~MuteStdout() { std::cout.clear(old_); }
  MuteStdout(const MuteStdout&) = delete;
  MuteStdout& operator=(const MuteStdout&) = delete;

private:
  std::ios::iostate old_;
};
}  // namespace

std::unique_ptr<SumoSource> startTraci(const config::TrafficConfig& cfg, const SumoRun& run) {
  checkNetFile(run.net);
  MuteStdout mute;
  return std::make_unique<SumoSourceImpl<Traci>>(cfg, run, cfg.gui ? "sumo-gui" : "sumo");
}

}  // namespace shm::traffic::sumo
