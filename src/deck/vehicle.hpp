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

/// Draws the vehicles into `frame` (grey), whose pixel (0, 0) corner sits at `origin` (deck
/// coordinates) with `gsd` m per pixel: all shadows first, then bodies with windows. Sets
/// `occlusion` (same size) to 1 on every pixel whose centre a vehicle body covers; shadows do not
/// occlude, the deck under them stays visible.
void drawVehicles(Image& frame, core::Mask& occlusion, const std::vector<VehicleView>& vehicles,
                  const core::Vec2& origin, double gsd);

}  // namespace shm::deck
