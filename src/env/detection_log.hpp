#pragma once
// The detections of an episode, deduplicated by location: the reward counts a crack once however
// many frames show it (a pause shows the same crack every step, neighbouring cells show its two
// ends), and the UAV cannot know the truth, so "the same crack" means "within the dedupe radius of
// one already logged". Each logged detection keeps its label against the truth for the metrics.

#include "detect/detection.hpp"
#include "detect/matching.hpp"

#include <vector>

namespace shm::env {

struct LoggedDetection {
  detect::Detection detection;  ///< deck coordinates
  detect::Match match;          ///< against the ground truth (metrics only)
  int step = 0;                 ///< step of the episode that found it (0 = the reset frame)
  double time_s = 0.0;          ///< simulated time it was found, s
};

/// Gap between two detections: the smaller of each region's distance to the other's main axis
/// widened by half its width, m; 0 when they overlap.
double detectionGap(const detect::Detection& a, const detect::Detection& b);

class DetectionLog {
public:
  /// `radius_m` (env.dedupe_radius_m, >= 0): a detection this close to a logged one is a repeat.
  explicit DetectionLog(double radius_m) : radius_(radius_m) {}

  /// Indices into `found` of the detections that are new: not within the radius of a logged one
  /// nor of an earlier new one in `found`. Does not change the log.
  std::vector<size_t> fresh(const std::vector<detect::Detection>& found) const;
  /// Appends one detection.
  void add(LoggedDetection d) { log_.push_back(std::move(d)); }

  const std::vector<LoggedDetection>& all() const { return log_; }
  size_t size() const { return log_.size(); }
  void clear() { log_.clear(); }

private:
  bool near(const detect::Detection& d, const detect::Detection& other) const;

  double radius_;
  std::vector<LoggedDetection> log_;
};

}  // namespace shm::env
