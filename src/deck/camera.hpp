#pragma once
// The UAV's nadir camera: altitude and field of view give the square footprint on the deck
// and the ground sample distance (GSD). The paper gives the footprint (scan range 100 m) and
// the altitude (50 m), which fixes the field of view at 2 atan(50 / 50) = 90 deg; a configured
// field of view instead lets the footprint follow the altitude.

#include "config/deck.hpp"
#include "core/geometry.hpp"

#include <cmath>

namespace shm::deck {

/// Footprint side on flat ground for a nadir camera: 2 h tan(fov / 2), m.
double footprintSide(double altitude_m, double fov_rad);

/// Field of view that gives a footprint of `footprint_m` from `altitude_m`: 2 atan(f / 2h), rad.
double fieldOfView(double footprint_m, double altitude_m);

/// A nadir camera. A default one is what makeCamera makes of the default configs
/// (config::UavConfig, config::CameraConfig).
struct Camera {
  double altitude_m = config::UavConfig{}.altitude_m;     ///< height above the deck, m
  double footprint_m = config::UavConfig{}.scan_range_m;  ///< side of the square footprint on the deck, m
  int frame_px = config::CameraConfig{}.frame_px;         ///< frame side, pixels
  double fov_rad = fieldOfView(footprint_m, altitude_m);  ///< full field of view across the square frame, rad
  double gsd_m = footprint_m / frame_px;                  ///< ground sample distance, m per pixel
};

/// The camera from the configs: field of view from camera.fov_deg, or when that is 0 from the
/// scan range at the altitude; GSD = footprint / frame_px. The settings follow their config
/// rules (loaded, or checked with config::validate).
Camera makeCamera(const config::UavConfig& uav, const config::CameraConfig& cam);

/// The footprint centred under the UAV at `centre` (deck coordinates): axis-aligned, since the
/// camera is carried north-up along the deck grid.
core::OrientedBox footprintAt(const Camera& cam, const core::Vec2& centre);

}  // namespace shm::deck
