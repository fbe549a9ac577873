#pragma once
// Where a net without a projection lies on the Earth, for the crack map's GeoJSON (RFC 7946:
// WGS84 longitude/latitude). A net with a projection (<location projParameter=...>, every net
// netconvert made from OpenStreetMap) carries its own and ignores these; the shipped bridges have
// none ("!"), so their net metres are placed on a local tangent plane at the origin below.

namespace shm::config {

struct GeoConfig {
  /// WGS84 longitude and latitude of net point (0, 0), deg. The shipped bridges are synthetic and
  /// lie nowhere: (0, 0), "Null Island", is GIS's common sign of a missing geo-reference, so a map
  /// shows the survey at its true size and shape without claiming a real place.
  double origin_lon_deg = 0.0;  ///< deg, [-180, 180]
  double origin_lat_deg = 0.0;  ///< deg, [-89, 89] (a tangent plane at a pole has no north)
  /// Compass bearing of the net's +y axis, deg clockwise from north. 0 keeps net x east and y
  /// north, as in every projected SUMO net.
  double heading_deg = 0.0;     ///< deg, [-360, 360]
};

}  // namespace shm::config
