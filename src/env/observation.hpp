#pragma once
// The observation: the paper's state S = {s_c, s_u, s_t, v_l} as a fixed-size vector whatever the
// grid size, so one network flies any bridge. Layout, in order:
// - an egocentric window of w x w cells centred on the UAV, five channels each (channel-major,
//   then rows from low to high y, then columns): on deck (surveyable), complete (v_l, what is
//   surveyed; a cell given up for traffic counts as done), crack detected there (s_c), traffic now
//   (s_t per cell), queued for a revisit (skipped); cells outside the grid are all zero;
// - s_u: the UAV column and row, each normalised to [0, 1] over the grid;
// - s_t of the UAV's cell, the pause counter over delta (capped at 1), the deck share inspected;
// - the way to work: one flag per move (up, down, left, right), set for the first move of the
//   shortest way to the nearest unfinished cell where no vehicle stands, round standing queues,
//   then to cells where one does, queued ones last (greedy.hpp's wayToWork); all zero when no
//   other is left. The survey map a UAV keeps, and the queues its camera sees, tell it this.
//   Without it a policy that sees no unfinished cell in its window must infer the way from the
//   pooled map, and one trained for an hour does not always do so (it oscillated beside the last
//   cell of some traffic-free surveys);
// - a k x k pooled map of unfinished work: per block, the share of its surveyable cells not yet
//   complete (0 for a block without any), so a policy can find far-away cells the window misses.

#include "deck/deck_model.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace shm::env {

inline constexpr int kWindowChannels = 5;
inline constexpr int kScalarFeatures = 5;
inline constexpr int kWayFeatures = 4;

/// Sizes of the observation parts (env.obs_window, env.obs_coarse).
struct ObservationLayout {
  int window = 5;  ///< odd window side, cells (env.obs_window; its rules are config::validate)
  int coarse = 4;  ///< pooled map side, blocks

  /// Total length: 5 w^2 + 5 + 4 + k^2.
  int size() const { return kWindowChannels * window * window + kScalarFeatures + kWayFeatures + coarse * coarse; }
};

/// The per-cell state the encoder reads, each vector indexed by grid index (Grid::index).
struct GridState {
  const deck::Grid* grid = nullptr;
  const std::vector<char>* surveyable = nullptr;
  const std::vector<char>* complete = nullptr;
  const std::vector<char>* crack = nullptr;
  const std::vector<std::uint8_t>* traffic = nullptr;
  const std::vector<char>* queued = nullptr;
  const std::vector<char>* given_up = nullptr;  ///< cells given up for traffic (rules.hpp), shown as done
  deck::Cell uav;
  int pauses = 0;        ///< consecutive pauses at the UAV's cell
  int pause_limit = 1;   ///< delta
  double coverage = 0.0; ///< inspected share of the deck area
  int way = -1;          ///< first move of the way to work (an Action index in [0, 4)), -1 for none
};

/// Encodes `s` into a vector of layout.size() floats, each in [0, 1].
Eigen::VectorXf encodeObservation(const ObservationLayout& layout, const GridState& s);

}  // namespace shm::env
