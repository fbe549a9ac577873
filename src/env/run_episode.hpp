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
};

/// Called after the reset and after every step, the env showing the new state.
using FrameCallback = std::function<void(const InspectionEnv&)>;

/// Runs an episode of `policy` from reset(seed); the policy draws from an Rng seeded from `seed`
/// (its own stream, apart from the env's). Ends at completion or truncation (env.max_steps).
EpisodeResult runEpisode(InspectionEnv& env, rl::Policy& policy, std::uint64_t seed, const FrameCallback& onFrame = {});

/// The logged detections as the crack map draws them: centre, the region's outline, confidence,
/// and as label what the truth says it was ("true_crack", "false_crack", "vehicle", "other").
std::vector<deck::Detection> crackMapDetections(const std::vector<LoggedDetection>& detections);

}  // namespace shm::env
