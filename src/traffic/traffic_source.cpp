#include "traffic/traffic_source.hpp"

#include <algorithm>
#include <cmath>

namespace shm::traffic {

long stepsFor(double seconds, double step) { return std::max(1L, std::lround(seconds / step)); }

NoTraffic::NoTraffic(double step_s) : step_(step_s) {}

void NoTraffic::advance(double seconds) { steps_ += stepsFor(seconds, step_); }

}  // namespace shm::traffic
