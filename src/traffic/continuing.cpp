#include "traffic/continuing.hpp"

namespace shm::traffic {

TrafficFactory continuingFactory(TrafficSource& shared) {
  return [&shared](std::uint64_t) { return std::make_unique<ContinuingTraffic>(shared); };
}

}  // namespace shm::traffic
