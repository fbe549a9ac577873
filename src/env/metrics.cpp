#include "env/metrics.hpp"

namespace shm::env {

void MetricsTracker::begin(int cracks_total) {
  m_ = EpisodeMetrics{};
  m_.cracks_total = cracks_total;
  found_.assign(size_t(cracks_total), 0);
  traffic_ = traffic::TrafficStats{};
}

void MetricsTracker::step(const Control& control, bool revisit, double reward) {
  ++m_.steps;
  m_.total_reward += reward;
  if (control.action == Action::Pause) {
    ++m_.pauses;
    m_.forced_pauses += control.forced;
  } else {
    ++m_.moves;
  }
  m_.skips += control.skip;
  m_.revisits += revisit;
}

void MetricsTracker::detection(const detect::Match& match) {
  ++m_.detections;
  if (match.kind == detect::MatchKind::TrueCrack && match.index >= 0 && size_t(match.index) < found_.size()) {
    if (!found_[size_t(match.index)]) ++m_.cracks_detected;
    found_[size_t(match.index)] = 1;
  } else {
    ++m_.false_detections;
  }
}

EpisodeMetrics MetricsTracker::snapshot(double time_s, double coverage, bool completed, bool truncated) const {
  EpisodeMetrics m = m_;
  m.completion_time_s = time_s;
  m.coverage = coverage;
  m.completed = completed;
  m.truncated = truncated;
  m.mean_vehicles_on_deck = traffic_.meanVehicles();
  m.mean_occupancy = traffic_.meanOccupancy();
  return m;
}

}  // namespace shm::env
