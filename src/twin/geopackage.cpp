#include "twin/geopackage.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cstring>

namespace shm::twin {

namespace {

constexpr std::uint32_t kWkbLine = 2, kWkbPolygon = 3;

template <typename T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));  // the machine is little-endian, as the blob says (flags bit 0)
  out.append(b, sizeof(T));
}

template <typename T>
T get(const std::string& in, size_t& at) {
  if (at + sizeof(T) > in.size()) throw core::Error("twin", "a geometry blob ends early");
  T v;
  std::memcpy(&v, in.data() + at, sizeof(T));
  at += sizeof(T);
  return v;
}

std::string header(const core::Polyline& pts) {
  std::string out = "GP";
  out.push_back(0);     // version 1.0 of the blob format
  out.push_back(0x03);  // little-endian, envelope [minx, maxx, miny, maxy]
  put<std::int32_t>(out, kWgs84);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const core::Vec2& p : pts) x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  for (double v : {x0, x1, y0, y1}) put<double>(out, v);
  return out;
}

void points(std::string& out, const core::Polyline& pts) {
  put<std::uint32_t>(out, std::uint32_t(pts.size()));
  for (const core::Vec2& p : pts) put<double>(out, p.x()), put<double>(out, p.y());
}

}  // namespace

std::string polygonBlob(const core::Polygon& ring) {
  core::Polyline closed(ring.begin(), ring.end());
  if (!closed.empty() && closed.front() != closed.back()) closed.push_back(closed.front());
  std::string out = header(closed);
  out.push_back(1);  // WKB little-endian
  put<std::uint32_t>(out, kWkbPolygon);
  put<std::uint32_t>(out, 1);
  points(out, closed);
  return out;
}

std::string lineBlob(const core::Polyline& line) {
  std::string out = header(line);
  out.push_back(1);
  put<std::uint32_t>(out, kWkbLine);
  points(out, line);
  return out;
}

core::Polyline blobPoints(const std::string& blob) {
  if (blob.size() < 8 || blob[0] != 'G' || blob[1] != 'P') throw core::Error("twin", "not a GeoPackage geometry blob");
  const int envelope = (blob[3] >> 1) & 0x7;
  static const int kEnvelopeDoubles[] = {0, 4, 6, 6, 8};
  if (envelope > 4) throw core::Error("twin", "a geometry blob has an unknown envelope");
  size_t at = 8 + size_t(kEnvelopeDoubles[envelope]) * 8;
  if (at >= blob.size() || blob[at] != 1) throw core::Error("twin", "a geometry blob is not little-endian WKB");
  ++at;
  const std::uint32_t type = get<std::uint32_t>(blob, at);
  if (type == kWkbPolygon && get<std::uint32_t>(blob, at) < 1) return {};
  if (type != kWkbPolygon && type != kWkbLine) throw core::Error("twin", "a geometry blob is neither a polygon nor a line");
  const std::uint32_t n = get<std::uint32_t>(blob, at);
  if (n > (blob.size() - at) / 16) throw core::Error("twin", "a geometry blob ends early");
  core::Polyline pts;
  for (std::uint32_t i = 0; i < n; ++i) {
    const double x = get<double>(blob, at);
    pts.emplace_back(x, get<double>(blob, at));
  }
  return pts;
}

const char* coreTablesSql() {
  return R"sql(
CREATE TABLE gpkg_spatial_ref_sys (
  srs_name TEXT NOT NULL, srs_id INTEGER NOT NULL PRIMARY KEY, organization TEXT NOT NULL,
  organization_coordsys_id INTEGER NOT NULL, definition TEXT NOT NULL, description TEXT);
INSERT INTO gpkg_spatial_ref_sys VALUES
  ('Undefined cartesian SRS', -1, 'NONE', -1, 'undefined', 'undefined cartesian coordinate reference system'),
  ('Undefined geographic SRS', 0, 'NONE', 0, 'undefined', 'undefined geographic coordinate reference system'),
  ('WGS 84 geodetic', 4326, 'EPSG', 4326,
   'GEOGCS["WGS 84",DATUM["WGS_1984",SPHEROID["WGS 84",6378137,298.257223563,AUTHORITY["EPSG","7030"]],AUTHORITY["EPSG","6326"]],PRIMEM["Greenwich",0,AUTHORITY["EPSG","8901"]],UNIT["degree",0.0174532925199433,AUTHORITY["EPSG","9122"]],AXIS["Latitude",NORTH],AXIS["Longitude",EAST],AUTHORITY["EPSG","4326"]]',
   'longitude/latitude coordinates in decimal degrees on the WGS 84 spheroid');
CREATE TABLE gpkg_contents (
  table_name TEXT NOT NULL PRIMARY KEY, data_type TEXT NOT NULL, identifier TEXT UNIQUE, description TEXT DEFAULT '',
  last_change DATETIME NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')),
  min_x DOUBLE, min_y DOUBLE, max_x DOUBLE, max_y DOUBLE, srs_id INTEGER,
  CONSTRAINT fk_gc_r_srs_id FOREIGN KEY (srs_id) REFERENCES gpkg_spatial_ref_sys(srs_id));
CREATE TABLE gpkg_geometry_columns (
  table_name TEXT NOT NULL, column_name TEXT NOT NULL, geometry_type_name TEXT NOT NULL, srs_id INTEGER NOT NULL,
  z TINYINT NOT NULL, m TINYINT NOT NULL,
  CONSTRAINT pk_geom_cols PRIMARY KEY (table_name, column_name),
  CONSTRAINT uk_gc_table_name UNIQUE (table_name),
  CONSTRAINT fk_gc_tn FOREIGN KEY (table_name) REFERENCES gpkg_contents(table_name),
  CONSTRAINT fk_gc_srs FOREIGN KEY (srs_id) REFERENCES gpkg_spatial_ref_sys (srs_id));
)sql";
}

}  // namespace shm::twin
