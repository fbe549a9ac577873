#include "env/traffic_feed.hpp"

namespace shm::env {

TrafficFactory continuingFactory(traffic::TrafficSource& shared) {
  return [&shared](std::uint64_t) { return std::make_unique<ContinuingTraffic>(shared); };
}

}  // namespace shm::env
