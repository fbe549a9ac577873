#pragma once
// Footprints as deck occupancy: which deck pixels a vehicle hides (occlusion for the camera and
// coverage) and which grid cells have traffic present (s_t of the observation, the pause rule).
// The fixed part (deck mask) is built once per bridge; update() rewrites the mutable part and
// touches only the pixels set by the previous update, so a step costs O(vehicle area).

#include "core/bridge.hpp"
#include "core/raster.hpp"
#include "traffic/traffic_source.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace shm::traffic {

class Occupancy {
public:
  /// Occupancy rasters over the deck at `resolution_m` per pixel (> 0).
  Occupancy(const core::BridgeGeometry& deck, double resolution_m);

  /// Rasterises the footprints (deck coordinates), replacing the previous state.
  void update(const std::vector<Footprint>& footprints);

  /// Pixels covered by a vehicle (1) or free (0); same size as deck().
  const core::Mask& occupied() const { return occupied_; }
  /// Pixels that belong to the deck.
  const core::Mask& deck() const { return deck_; }
  /// Covered deck pixels / deck pixels, in [0, 1].
  double fraction() const;
  /// Vehicles passed to the last update().
  size_t vehicles() const { return vehicles_; }
  /// Covered deck pixels.
  size_t coveredPixels() const { return covered_; }

  /// Cells of a cols x rows grid of `cell_m` squares from the deck origin (row-major, row = deck y)
  /// that hold at least one covered deck pixel: 1 = traffic present.
  std::vector<std::uint8_t> cells(double cell_m, int cols, int rows) const;

private:
  core::Mask deck_;
  core::Mask occupied_;
  size_t deckPixels_ = 0;
  std::vector<std::uint32_t> set_;  ///< indices of the pixels set by the last update
  size_t covered_ = 0;
  size_t vehicles_ = 0;
};

/// Running means of the per-step traffic figures written to summary.json.
class TrafficStats {
public:
  /// Adds one step's state.
  void add(const Occupancy& occ);
  size_t samples() const { return n_; }
  /// Mean number of vehicles on the deck per step.
  double meanVehicles() const { return n_ ? vehicles_ / double(n_) : 0.0; }
  /// Mean fraction of the deck area covered by vehicles.
  double meanOccupancy() const { return n_ ? occupancy_ / double(n_) : 0.0; }

private:
  size_t n_ = 0;
  double vehicles_ = 0.0;
  double occupancy_ = 0.0;
};

/// Occupancy at `resolution_m` (traffic.occupancy_resolution_m), its raster size checked first
/// against `max_raster_mb` (limits.max_raster_mb): core::Error(where, ...) names the keys.
Occupancy checkedOccupancy(const core::BridgeGeometry& deck, double resolution_m, double max_raster_mb,
                           const std::string& where);

}  // namespace shm::traffic
