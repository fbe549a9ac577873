#include "deck/camera.hpp"

#include <cmath>

namespace shm::deck {

double footprintSide(double altitude_m, double fov_rad) { return 2.0 * altitude_m * std::tan(0.5 * fov_rad); }

double fieldOfView(double footprint_m, double altitude_m) { return 2.0 * std::atan(0.5 * footprint_m / altitude_m); }

Camera makeCamera(const config::UavConfig& uav, const config::CameraConfig& cam) {
  Camera c;
  c.altitude_m = uav.altitude_m;
  c.frame_px = cam.frame_px;
  if (cam.fov_deg > 0.0) {
    c.fov_rad = cam.fov_deg * M_PI / 180.0;
    c.footprint_m = footprintSide(uav.altitude_m, c.fov_rad);
  } else {
    c.footprint_m = uav.scan_range_m;
    c.fov_rad = fieldOfView(uav.scan_range_m, uav.altitude_m);
  }
  c.gsd_m = c.footprint_m / c.frame_px;
  return c;
}

core::OrientedBox footprintAt(const Camera& cam, const core::Vec2& centre) {
  return core::OrientedBox{centre, cam.footprint_m, cam.footprint_m, 0.0};
}

}  // namespace shm::deck
