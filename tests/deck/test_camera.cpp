#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "deck/camera.hpp"

using namespace shm;
using namespace shm::deck;

TEST_CASE("paper camera: 100 m scan range at 50 m is a 90 degree field of view", "[deck]") {
  const Camera c = makeCamera(config::UavConfig{}, config::CameraConfig{});
  CHECK(c.footprint_m == Approx(100.0));
  CHECK(c.fov_rad == Approx(M_PI / 2));
  CHECK(c.gsd_m == Approx(100.0 / 512));
  CHECK(c.frame_px == 512);
}

TEST_CASE("a default camera is the default configs' camera, and follows them", "[deck]") {
  const Camera d;
  const Camera c = makeCamera(config::UavConfig{}, config::CameraConfig{});
  CHECK(d.altitude_m == c.altitude_m);
  CHECK(d.footprint_m == c.footprint_m);
  CHECK(d.frame_px == c.frame_px);
  CHECK(d.fov_rad == c.fov_rad);
  CHECK(d.gsd_m == c.gsd_m);
}

TEST_CASE("footprint follows the altitude for a configured field of view", "[deck]") {
  config::UavConfig uav;
  config::CameraConfig cam;
  cam.fov_deg = 60.0;
  uav.altitude_m = 30.0;
  const Camera c = makeCamera(uav, cam);
  CHECK(c.footprint_m == Approx(2 * 30.0 * std::tan(M_PI / 6)));  // 34.64 m
  CHECK(c.gsd_m == Approx(c.footprint_m / 512));
  CHECK(footprintSide(50.0, fieldOfView(100.0, 50.0)) == Approx(100.0));
  const core::OrientedBox b = footprintAt(c, core::Vec2(10, 20));
  CHECK(b.length == Approx(c.footprint_m));
  CHECK(b.width == Approx(c.footprint_m));
  CHECK(b.center == core::Vec2(10, 20));
}
