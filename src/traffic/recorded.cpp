#include "traffic/recorded.hpp"

#include <algorithm>

namespace shm::traffic {

TrafficRecording::TrafficRecording(TrafficSource& source, double seconds) : step_(source.stepLength()) {
  const long n = std::max(1L, stepsFor(seconds, step_));
  frames_.reserve(std::size_t(n));
  frames_.push_back(source.footprints());
  for (long i = 1; i < n; ++i) {
    try {
      source.advance(step_);
    } catch (const RecordingEnded&) {
      break;  // a replayed recording ran out: keep what it had
    }
    frames_.push_back(source.footprints());
  }
}

double TrafficRecording::meanVehicles() const {
  double n = 0;
  for (const auto& f : frames_) n += double(f.size());
  return n / double(frames_.size());
}

TrafficFactory recordedFactory(std::shared_ptr<const TrafficRecording> rec) {
  return [rec](std::uint64_t seed) {
    return std::make_unique<RecordedTraffic>(rec, std::size_t(seed % std::uint64_t(rec->frames())));
  };
}

}  // namespace shm::traffic
