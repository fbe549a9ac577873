#pragma once
// Per-episode figures for summary.json and episodes.csv. The reward side uses what the detector
// reported; the crack figures use the truth (each logged detection's match), which the UAV never
// sees. Accumulated step by step by MetricsTracker, read at any time as a snapshot.

#include "detect/matching.hpp"
#include "env/rules.hpp"
#include "traffic/occupancy.hpp"

#include <vector>

namespace shm::env {

struct EpisodeMetrics {
  double total_reward = 0.0;
  double completion_time_s = 0.0;  ///< simulated seconds from reset to completion (or to the end)
  long steps = 0;
  long moves = 0;
  long pauses = 0;                 ///< steps spent pausing, forced or chosen
  long forced_pauses = 0;          ///< pauses the rule imposed on a requested move
  long skips = 0;                  ///< cells left incomplete and queued for a revisit
  long revisits = 0;               ///< moves into a cell visited before
  int cracks_total = 0;            ///< real cracks on the deck
  int cracks_detected = 0;         ///< real cracks some logged detection matched
  int detections = 0;              ///< logged (deduplicated) detections
  int false_detections = 0;        ///< logged detections matching no real crack
  double coverage = 0.0;           ///< inspected share of the deck area
  double mean_vehicles_on_deck = 0.0;
  double mean_occupancy = 0.0;     ///< mean share of the deck area under vehicles
  int cells_given_up = 0;          ///< cells still blocked on their revisit: not inspected because of traffic
  int cells_revisited = 0;         ///< cells skipped, then completed on a revisit
  bool completed = false;          ///< every surveyable cell complete or given up (env/rules.hpp)
  bool truncated = false;          ///< cut at env.max_steps
};

class MetricsTracker {
public:
  /// Starts an episode on a deck with `cracks_total` real cracks.
  void begin(int cracks_total);
  /// Counts one step: what was taken and the reward it earned.
  void step(const Control& control, bool revisit, double reward);
  /// Samples the traffic on the deck (once per observed frame, the reset's included).
  void traffic(const traffic::Occupancy& occ) { traffic_.add(occ); }
  /// Counts one logged detection by its match against the truth.
  void detection(const detect::Match& match);

  /// The figures so far, with the episode's current time, coverage and end flags.
  EpisodeMetrics snapshot(double time_s, double coverage, bool completed, bool truncated) const;

private:
  EpisodeMetrics m_;
  std::vector<char> found_;
  traffic::TrafficStats traffic_;
};

}  // namespace shm::env
