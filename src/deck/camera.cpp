#include "deck/camera.hpp"

#include "core/error.hpp"

#include <cmath>

namespace shm::deck {

double footprintSide(double altitude_m, double fov_rad) { return 2.0 * altitude_m * std::tan(0.5 * fov_rad); }

double fieldOfView(double footprint_m, double altitude_m) { return 2.0 * std::atan(0.5 * footprint_m / altitude_m); }

Camera makeCamera(const config::UavConfig& uav, const config::CameraConfig& cam) {
  if (!(uav.altitude_m > 0.0)) throw core::Error("camera", "uav.altitude_m must be positive, got " + std::to_string(uav.altitude_m));
  if (cam.frame_px <= 0) throw core::Error("camera", "camera.frame_px must be positive, got " + std::to_string(cam.frame_px));
  if (cam.fov_deg < 0.0 || cam.fov_deg >= 180.0)
    throw core::Error("camera", "camera.fov_deg must be in [0, 180), got " + std::to_string(cam.fov_deg));
  Camera c;
  c.altitude_m = uav.altitude_m;
  c.frame_px = cam.frame_px;
  if (cam.fov_deg > 0.0) {
    c.fov_rad = cam.fov_deg * M_PI / 180.0;
    c.footprint_m = footprintSide(uav.altitude_m, c.fov_rad);
  } else {
    if (!(uav.scan_range_m > 0.0)) throw core::Error("camera", "uav.scan_range_m must be positive");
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
