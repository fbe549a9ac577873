#pragma once
// One whole episode for the experiment layer: reset, ask the policy step by step until the survey
// completes or is truncated, and hand back the metrics with what the crack map and the video need
// (the UAV's path and the logged detections). A frame callback sees the env after the reset and
// after every step, so a recorder can draw the frame, the vehicles, the path and the figures.

#include "deck/crack_map.hpp"
#include "env/inspection_env.hpp"
#include "rl/policy.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace shm::env {

struct EpisodeResult {
  std::uint64_t seed = 0;
  EpisodeMetrics metrics;
  std::vector<deck::Cell> cells;           ///< cells flown over in order, the base first
  core::Polyline path;                     ///< the same as cell centres, deck coordinates, m
  std::vector<LoggedDetection> detections; ///< deduplicated, with their match against the truth
  double lower_bound_s = 0.0;              ///< surveyLowerBound_s after the reset
};

/// Called after the reset and after every step, the env showing the new state.
using FrameCallback = std::function<void(const InspectionEnv&)>;

/// A lower bound on the survey's completion time from the env's state right after reset: every
/// surveyable cell not yet complete, the UAV's own aside, has to be seen from above, and one
/// position sees at most the cells its camera footprint overlaps (1 when the cell is the footprint,
/// the default grid), each new position costs a move; so ceil(cells left / cells per frame) moves
/// at the move's duration (cell / speed in whole traffic steps). Traffic is left out: a survey with
/// no pause reaches it (a serpentine over a free rectangular deck does), and traffic only adds.
double surveyLowerBound_s(const InspectionEnv& env);

/// Runs an episode of `policy` from reset(seed); the policy draws from an Rng seeded from `seed`
/// (its own stream, apart from the env's). Ends at completion or truncation (env.max_steps).
EpisodeResult runEpisode(InspectionEnv& env, rl::Policy& policy, std::uint64_t seed, const FrameCallback& onFrame = {});

/// The logged detections as the crack map draws them: centre, the region's outline, confidence,
/// and as label what the truth says it was ("true_crack", "false_crack", "vehicle", "other").
std::vector<deck::Detection> crackMapDetections(const std::vector<LoggedDetection>& detections);

}  // namespace shm::env
