#pragma once
// Recorded traffic: one simulation, warm-up paid once, recorded for a fixed stretch of simulated
// time and replayed as a loop. An episode starts at an offset its seed fixes, so episodes see
// different traffic and stay deterministic per seed (what PPO's replay-based resume needs) while
// SUMO is no longer in the training loop.

#include "traffic/traffic_source.hpp"

#include <cstddef>
#include <memory>
#include <vector>

namespace shm::traffic {

/// A stretch of traffic held in memory: the footprints at every simulation step.
class TrafficRecording {
public:
  /// Records `source` from its current time for `seconds` simulated seconds (at least one step).
  /// A source that ends earlier (RecordingEnded, from an FCD replay) ends the recording there.
  TrafficRecording(TrafficSource& source, double seconds);

  std::size_t frames() const { return frames_.size(); }
  double stepLength() const { return step_; }
  /// Footprints of frame `i`, taken modulo frames().
  const std::vector<Footprint>& at(std::size_t i) const { return frames_[i % frames_.size()]; }
  /// Mean vehicles on the deck over the recording.
  double meanVehicles() const;

private:
  std::vector<std::vector<Footprint>> frames_;
  double step_;
};

/// A view of a recording that starts at frame `start` and loops at its end; its clock starts at 0.
class RecordedTraffic final : public TrafficSource {
public:
  RecordedTraffic(std::shared_ptr<const TrafficRecording> rec, std::size_t start)
      : rec_(std::move(rec)), start_(start) {}

  void advance(double seconds) override { steps_ += std::size_t(stepsFor(seconds, rec_->stepLength())); }
  double time() const override { return double(steps_) * rec_->stepLength(); }
  const std::vector<Footprint>& footprints() const override { return rec_->at(start_ + steps_); }
  double stepLength() const override { return rec_->stepLength(); }

private:
  std::shared_ptr<const TrafficRecording> rec_;
  std::size_t start_;
  std::size_t steps_ = 0;
};

/// A factory of RecordedTraffic views; the episode's traffic seed picks the start frame.
TrafficFactory recordedFactory(std::shared_ptr<const TrafficRecording> rec);

}  // namespace shm::traffic
