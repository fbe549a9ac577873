#pragma once
// Traffic footprints as the camera and the coverage see them. Only vehicles that can touch the
// camera footprint are kept: at high density hundreds of vehicles are on the deck, a frame shows
// a handful, and every kept one costs rasterisation. The cells where a vehicle stands are read off
// the same footprints, for the observation's way to work.

#include "core/geometry.hpp"
#include "core/raster.hpp"
#include "deck/deck_model.hpp"
#include "detect/detection.hpp"
#include "deck/vehicle.hpp"
#include "traffic/traffic_source.hpp"

#include <cstdint>
#include <vector>

namespace shm::env {

/// True when `box` may overlap `view`: its bounding circle against the view's axis-aligned bounds.
bool mayOverlap(const core::OrientedBox& box, const core::OrientedBox& view);

/// The footprints that may overlap `view`, as VehicleViews (kind from the SUMO type, a stable
/// paint grey from the id). `out` is reused.
void vehiclesInView(const std::vector<traffic::Footprint>& footprints, const core::OrientedBox& view,
                    std::vector<deck::VehicleView>& out);

/// True when a detection lies on the vehicles marked in `hidden` (a frame's mask: pixel (0, 0)
/// corner at `origin`, `gsd` m per pixel, non-zero on a vehicle's drawn extent): its region's
/// centre, or at least half of the points along its axis, fall on marked pixels. A crack running
/// under a vehicle keeps its visible pieces, whose axes lie off the vehicle.
bool onVehicle(const detect::Detection& d, const core::Mask& hidden, const core::Vec2& origin, double gsd);

/// Per cell of `grid`, by grid index: 1 where a vehicle stands, i.e. the centre of a footprint
/// slower than `below_mps` (env.standing_speed_mps) lies in the cell: a queue or a stop.
std::vector<std::uint8_t> standingCells(const std::vector<traffic::Footprint>& footprints, const deck::Grid& grid,
                                        double below_mps);

}  // namespace shm::env
