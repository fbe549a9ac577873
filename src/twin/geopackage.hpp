#pragma once
// The OGC GeoPackage encoding (OGC 12-128r18, version 1.2.1) as far as the twin needs it: the
// required metadata tables, and geometries as GeoPackage binary blobs (header "GP", version 0,
// flags = little-endian with an xy envelope, srs_id, envelope [minx, maxx, miny, maxy], then
// ISO WKB). Coordinates are WGS84 longitude, latitude (EPSG:4326), as in the GeoJSON of a run.

#include "core/geometry.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace shm::twin {

inline constexpr std::int32_t kApplicationId = 0x47504B47;  ///< "GPKG" (GeoPackage 1.2 Req. 2)
inline constexpr std::int32_t kUserVersion = 10200;         ///< GeoPackage 1.2 (Req. 2)
inline constexpr std::int32_t kWgs84 = 4326;                ///< srs_id of every layer

/// The GeoPackage blob of a polygon with one exterior ring (lon, lat; closed here if not closed).
std::string polygonBlob(const core::Polygon& ring);
/// The GeoPackage blob of a line string (lon, lat).
std::string lineBlob(const core::Polyline& line);
/// The exterior ring of a polygon blob (closed), or the points of a line string blob. Throws
/// core::Error("twin", ...) for a blob that is not one of these two.
core::Polyline blobPoints(const std::string& blob);

/// SQL creating gpkg_spatial_ref_sys (with the rows -1, 0 and 4326 that Req. 11 asks for),
/// gpkg_contents and gpkg_geometry_columns.
const char* coreTablesSql();

}  // namespace shm::twin
