#pragma once
// SUMO-net metres to WGS84 longitude/latitude, for maps (GeoJSON, RFC 7946 Sec. 4). Two ways:
//   projected      a net with a projection: net = projected + netOffset (SUMO's <location>), and
//                  the projParameter string (a PROJ definition, UTM for every OSM import) is
//                  inverted by PROJ into WGS84 (EPSG:4326), datum shift included;
//   tangent plane  a net without one (projParameter "!"): net metres are east/north metres on the
//                  plane touching the WGS84 ellipsoid at config geo.origin_*, turned by
//                  geo.heading_deg, and taken onto the ellipsoid by PROJ (topocentric -> geodetic).
// PROJ stays private to this module. A GeoReference is not safe to use from two threads at once.

#include "config/geo.hpp"
#include "core/geometry.hpp"

#include <memory>
#include <string>

namespace shm::geo {

class GeoReference {
public:
  /// A net with projection `proj_parameter` (SUMO's projParameter) and offset `net_offset_m`.
  /// Throws core::Error("geo", ...) naming the definition when PROJ cannot use it.
  static GeoReference projected(const std::string& proj_parameter, const core::Vec2& net_offset_m);
  /// Net metres on the local tangent plane of `geo` (origin, heading).
  static GeoReference tangentPlane(const config::GeoConfig& geo);
  /// The net's own projection when it has one (`proj_parameter` not "!" and not empty), else the
  /// tangent plane of `geo`.
  static GeoReference forNet(const std::string& proj_parameter, const core::Vec2& net_offset_m,
                             const config::GeoConfig& geo);

  /// WGS84 (longitude, latitude) of a net point, deg. Throws core::Error("geo", ...) for a point
  /// the projection cannot invert.
  core::Vec2 lonLat(const core::Vec2& net_m) const;
  /// One line for a map's metadata: the PROJ definition, or the tangent plane's origin and heading.
  const std::string& description() const { return description_; }

private:
  struct Impl;
  GeoReference(std::shared_ptr<Impl> impl, std::string description);
  std::shared_ptr<Impl> impl_;
  std::string description_;
};

}  // namespace shm::geo
