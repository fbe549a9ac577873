#pragma once
// Vehicles as the camera sees them from above: body, windows, shadow. deck/ does not know the
// traffic module; env/ turns traffic footprints into VehicleViews.

#include "core/geometry.hpp"
#include "core/raster.hpp"
#include "deck/image.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace shm::deck {

enum class VehicleKind { Car, Van, Truck, Bus };

struct VehicleView {
  core::OrientedBox box;              ///< footprint on the deck, deck coordinates; heading = front
  VehicleKind kind = VehicleKind::Car;
  std::uint8_t body_grey = 200;       ///< paint as a grey level (see bodyGreyFor)
};

/// Kind from a SUMO vehicle type or class name: "truck", "trailer", "lorry" -> Truck; "bus",
/// "coach" -> Bus; "van", "delivery" -> Van; anything else -> Car. Case-insensitive.
VehicleKind vehicleKind(const std::string& type);

/// A stable paint grey for a vehicle id, drawn from the common car colours (white, silver,
/// grey, black, red, blue) as seen in grey.
std::uint8_t bodyGreyFor(const std::string& id);

/// The footprints alone, e.g. for coverage.
std::vector<core::OrientedBox> footprints(const std::vector<VehicleView>& vehicles);

/// Where drawVehicles paints a vehicle: the convex hull of its body and its shadow (deck
/// coordinates), every side pushed out by `margin_m` (>= 0). The shadow darkens the deck just
/// beside the body and windows make edges inside it, so a detector that must not report vehicles
/// has to be blind over all of this, and a little beyond, where the smoothed edges still reach.
core::Polygon drawnExtent(const VehicleView& v, double margin_m = 0.0);

/// Sets `mask` (pixel (0, 0) corner at `origin`, deck coordinates, `gsd` m per pixel) to 1 on
/// every pixel whose centre lies in a vehicle's drawnExtent(v, margin_m); other pixels are kept.
/// Returns how many pixels were set.
size_t markDrawnExtents(core::Mask& mask, const std::vector<VehicleView>& vehicles, const core::Vec2& origin,
                        double gsd, double margin_m);

/// Draws the vehicles into `frame` (grey), whose pixel (0, 0) corner sits at `origin` (deck
/// coordinates) with `gsd` m per pixel: all shadows first, then bodies with windows. Sets
/// `occlusion` (same size) to 1 on every pixel whose centre a vehicle body covers; shadows do not
/// occlude, the deck under them stays visible.
void drawVehicles(Image& frame, core::Mask& occlusion, const std::vector<VehicleView>& vehicles,
                  const core::Vec2& origin, double gsd);

}  // namespace shm::deck
