#pragma once
// An episode split MuJoCo style: EpisodeModel is what reset() fixes (the features on the deck and
// the texture they are painted into), EpisodeState what step() changes (the UAV, its survey, the
// detections, the metrics). The deck model and camera live in the env, fixed for its lifetime.

#include "core/geometry.hpp"
#include "core/rng.hpp"
#include "deck/coverage.hpp"
#include "deck/ground_truth.hpp"
#include "deck/surface.hpp"
#include "env/detection_log.hpp"
#include "env/metrics.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace shm::env {

struct EpisodeModel {
  std::uint64_t seed = 0;
  deck::GroundTruth truth;    ///< real and false cracks, deck coordinates
  deck::DeckTexture texture;  ///< the static deck frames are cropped from
};

struct EpisodeState {
  deck::Cell uav;                      ///< current cell
  int pauses = 0;                      ///< consecutive pauses at the current cell (Alg. 1's t_pause)
  int steps = 0;
  double start_time_s = 0.0;           ///< traffic clock at reset, s
  double time_s = 0.0;                 ///< simulated seconds since reset
  // Per cell, by grid index.
  std::vector<char> visited;           ///< v_l: the UAV has been over it
  std::vector<char> complete;          ///< inspected share reached the completion fraction (1 off the deck)
  std::vector<char> crack;             ///< s_c: a logged detection lies in it
  std::vector<char> queued;            ///< skipped and not yet complete
  std::vector<char> given_up;          ///< skipped again on its revisit: not inspected because of traffic (rules.hpp)
  std::vector<char> revisited;         ///< skipped once, then completed on a revisit (the crack map marks these)
  std::vector<std::uint8_t> traffic;   ///< s_t per cell, now
  std::vector<std::uint8_t> standing;  ///< per cell, now: a vehicle stands there (env/vehicles.hpp's standingCells)
  std::vector<int> revisit_queue;      ///< skipped cells in the order they were left; complete ones drop out
  std::unique_ptr<deck::Coverage> coverage;  ///< pixels seen unoccluded
  DetectionLog detections{0.0};
  MetricsTracker metrics;
  std::vector<deck::Cell> path;        ///< cells flown over, the base first
  std::vector<core::OrientedBox> looked_at;  ///< deck squares close-ups showed: a spot in one is not looked at again
  core::Rng noise{0};                  ///< sensor noise of the frames
  int pending_cracks = 0;              ///< cracks found by the reset frame, paid with the first step
  bool completed = false;
  bool truncated = false;
  bool end_paid = false;               ///< r_e was given (completion is rewarded once)
};

}  // namespace shm::env
