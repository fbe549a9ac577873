#include "geo/geo_reference.hpp"

#include "config/settings.hpp"
#include "core/error.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace shm;
using Catch::Matchers::Contains;

namespace {

constexpr double kA = 6378137.0, kF = 1 / 298.257223563;  // WGS84
constexpr double kDeg = std::numbers::pi / 180.0;

// UTM easting/northing of a northern-hemisphere WGS84 point by Snyder's series (USGS Professional
// Paper 1395, eqs. 8-9 to 8-13, 3-21), written here without PROJ so the check is independent.
core::Vec2 utmNorth(double lon_deg, double lat_deg, int zone) {
  const double e2 = kF * (2 - kF), ep2 = e2 / (1 - e2), k0 = 0.9996;
  const double phi = lat_deg * kDeg, lam0 = (-183.0 + 6.0 * zone) * kDeg;
  const double N = kA / std::sqrt(1 - e2 * std::sin(phi) * std::sin(phi));
  const double T = std::tan(phi) * std::tan(phi), C = ep2 * std::cos(phi) * std::cos(phi);
  const double A = (lon_deg * kDeg - lam0) * std::cos(phi);
  const double e4 = e2 * e2, e6 = e4 * e2;
  const double M = kA * ((1 - e2 / 4 - 3 * e4 / 64 - 5 * e6 / 256) * phi - (3 * e2 / 8 + 3 * e4 / 32 + 45 * e6 / 1024) * std::sin(2 * phi) +
                         (15 * e4 / 256 + 45 * e6 / 1024) * std::sin(4 * phi) - (35 * e6 / 3072) * std::sin(6 * phi));
  const double x = k0 * N * (A + (1 - T + C) * std::pow(A, 3) / 6 + (5 - 18 * T + T * T + 72 * C - 58 * ep2) * std::pow(A, 5) / 120);
  const double y = k0 * (M + N * std::tan(phi) * (A * A / 2 + (5 - T + 9 * C + 4 * C * C) * std::pow(A, 4) / 24 +
                                                  (61 - 58 * T + T * T + 600 * C - 330 * ep2) * std::pow(A, 6) / 720));
  return {500000.0 + x, y};
}

}  // namespace

TEST_CASE("a net with a UTM projection: net point to the known longitude/latitude", "[geo]") {
  // By Austin's Drake Bridge (an OSM net's bridge), 97.7489 W 30.2619 N, in UTM zone 14 as netconvert
  // projects it; the net is shifted by netOffset as SUMO stores it (net = projected + netOffset).
  const double lon = -97.7489, lat = 30.2619;
  const core::Vec2 utm = utmNorth(lon, lat, 14);
  const core::Vec2 offset(-620000.0, -3348000.0);
  const geo::GeoReference ref =
      geo::GeoReference::projected("+proj=utm +zone=14 +ellps=WGS84 +datum=WGS84 +units=m +no_defs", offset);
  const core::Vec2 ll = ref.lonLat(utm + offset);
  CHECK(ll.x() == Approx(lon).margin(1e-7));  // 1e-7 deg: about 1 cm
  CHECK(ll.y() == Approx(lat).margin(1e-7));
  // 100 m north in the net is about 100 m / 110.85 km per degree of latitude there.
  const core::Vec2 north = ref.lonLat(utm + offset + core::Vec2(0, 100));
  CHECK((north.y() - lat) * 110852.0 == Approx(100.0).margin(0.2));
  CHECK_THAT(ref.description(), Contains("+proj=utm +zone=14"));
}

TEST_CASE("a net without a projection: a local tangent plane at the configured origin", "[geo]") {
  config::GeoConfig g;
  g.origin_lon_deg = 10.0;
  g.origin_lat_deg = 50.0;
  const geo::GeoReference ref = geo::GeoReference::forNet("!", core::Vec2(5, 5), g);
  const core::Vec2 o = ref.lonLat(core::Vec2(0, 0));
  CHECK(o.x() == Approx(10.0).margin(1e-9));
  CHECK(o.y() == Approx(50.0).margin(1e-9));
  // Radii of curvature at 50 deg: meridian M and prime vertical N; 1 km is short enough that
  // the plane and the ellipsoid differ by far less than 1e-8 deg.
  const double e2 = kF * (2 - kF), s = std::sin(50 * kDeg);
  const double M = kA * (1 - e2) / std::pow(1 - e2 * s * s, 1.5), N = kA / std::sqrt(1 - e2 * s * s);
  const core::Vec2 north = ref.lonLat(core::Vec2(0, 1000));
  CHECK(north.x() == Approx(10.0).margin(1e-9));
  CHECK(north.y() - 50.0 == Approx(1000.0 / M / kDeg).margin(1e-8));
  const core::Vec2 east = ref.lonLat(core::Vec2(1000, 0));
  CHECK(east.x() - 10.0 == Approx(1000.0 / (N * std::cos(50 * kDeg)) / kDeg).margin(1e-8));
  CHECK_THAT(ref.description(), Contains("tangent plane at lon 10, lat 50"));

  g.heading_deg = 90.0;  // net +y points east, net +x south
  const geo::GeoReference turned = geo::GeoReference::tangentPlane(g);
  CHECK(turned.lonLat(core::Vec2(0, 1000)).x() == Approx(east.x()).margin(1e-9));
  CHECK(turned.lonLat(core::Vec2(1000, 0)).y() == Approx(50.0 - (north.y() - 50.0)).margin(1e-8));
}

TEST_CASE("a projParameter PROJ cannot read is named", "[geo]") {
  CHECK_THROWS_WITH(geo::GeoReference::projected("+proj=nonsense", core::Vec2::Zero()),
                    Contains("geo: cannot use projParameter '+proj=nonsense'"));
}

TEST_CASE("config geo: defaults and ranges", "[geo]") {
  const config::Settings d = config::parseSettings("");
  CHECK(d.geo.origin_lon_deg == 0.0);
  CHECK(d.geo.origin_lat_deg == 0.0);
  CHECK(d.geo.heading_deg == 0.0);
  const config::Settings s = config::parseSettings("geo:\n  origin_lon_deg: -97.7\n  origin_lat_deg: 30.3\n  heading_deg: 12\n");
  CHECK(s.geo.origin_lon_deg == -97.7);
  CHECK(s.geo.heading_deg == 12.0);
  CHECK_THROWS_WITH(config::parseSettings("geo:\n  origin_lat_deg: 95\n", "g.yaml"), Contains("geo.origin_lat_deg"));
  CHECK_THROWS_WITH(config::parseSettings("geo:\n  origin_lon: 5\n", "g.yaml"), Contains("origin_lon_deg"));
}
