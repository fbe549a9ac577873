#pragma once
// What the UAV has really seen: a deck pixel (coverage resolution, 0.5 m by default) is
// inspected once a frame has shown it unoccluded. Mutable state of an episode, beside the fixed
// DeckModel. A cell completes when a given fraction of its deck pixels is inspected and no
// connected patch of the rest is larger than a given area: the slivers that passing traffic
// leaves are accepted, the deck under a vehicle standing there (a passenger car is 9 m^2) is not.

#include "core/geometry.hpp"
#include "core/raster.hpp"
#include "deck/deck_model.hpp"

#include <vector>

namespace shm::deck {

class Coverage {
public:
  /// Nothing inspected yet. Keeps a reference to `model`, which must outlive the coverage.
  explicit Coverage(const DeckModel& model);

  /// Back to nothing inspected, keeping the rasters: a new episode without a new allocation.
  void clear();

  /// Marks the deck pixels whose centre lies inside `view` (the camera footprint) and inside no
  /// box of `occluders` (vehicle footprints) as inspected; returns how many were new.
  size_t observe(const core::OrientedBox& view, const std::vector<core::OrientedBox>& occluders);

  /// Inspected share of the deck pixels of a cell, 0-1 (1 for a cell without deck area).
  double cellFraction(const Cell& cell) const;
  /// Deck area of the largest 4-connected patch of the cell's deck pixels not inspected, m^2.
  double largestUnseenPatch_m2(const Cell& cell) const;
  /// True when at least `fraction` (env.cell_complete_fraction) of the cell is inspected and no
  /// unseen patch of it exceeds `max_patch_m2` (env.max_unseen_patch_m2).
  bool cellComplete(const Cell& cell, double fraction, double max_patch_m2) const;
  /// Inspected share of the whole deck area, 0-1.
  double fraction() const;
  /// Inspected deck pixels so far.
  size_t inspectedPixels() const { return total_; }
  /// 1 where inspected; the model's mask geometry.
  const core::Mask& inspected() const { return seen_; }

private:
  const DeckModel& model_;
  core::Mask seen_;
  core::Mask scratch_;            // occluder pixels of the current observation, cleared after
  std::vector<int> cell_seen_;    // per grid index
  std::vector<int> col_cell_, row_cell_;  // grid column / row of each pixel column / row (-1 outside)
  std::vector<int> col_first_, row_first_;  // first pixel column / row of each grid column / row
  std::vector<int> col_end_, row_end_;      // one past the last
  size_t total_ = 0;
  size_t deck_total_ = 0;
};

}  // namespace shm::deck
