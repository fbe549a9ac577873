#include "geo/geo_reference.hpp"

#include "core/error.hpp"

#include <proj.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace shm::geo {

struct GeoReference::Impl {
  PJ_CONTEXT* ctx = nullptr;
  PJ* pj = nullptr;
  core::Vec2 offset = core::Vec2::Zero();  ///< net -> projected: subtract (projected case)
  double cos_h = 1.0, sin_h = 0.0;          ///< net -> east/north rotation (tangent-plane case)
  bool topocentric = false;

  ~Impl() {
    if (pj) proj_destroy(pj);
    if (ctx) proj_context_destroy(ctx);
  }
};

namespace {

std::string projError(PJ_CONTEXT* ctx) {
  const char* s = proj_context_errno_string(ctx, proj_context_errno(ctx));
  return s ? s : "unknown PROJ error";
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

GeoReference::GeoReference(std::shared_ptr<Impl> impl, std::string description)
    : impl_(std::move(impl)), description_(std::move(description)) {}

GeoReference GeoReference::projected(const std::string& proj_parameter, const core::Vec2& net_offset_m) {
  auto impl = std::make_shared<Impl>();
  impl->ctx = proj_context_create();
  // SUMO writes PROJ.4 strings without "+type=crs"; PROJ 6+ needs it to read them as a CRS.
  const std::string source = proj_parameter.find("+type=crs") == std::string::npos ? proj_parameter + " +type=crs" : proj_parameter;
  PJ* raw = proj_create_crs_to_crs(impl->ctx, source.c_str(), "EPSG:4326", nullptr);
  if (!raw)
    throw core::Error("geo", "cannot use projParameter '" + proj_parameter + "': " + projError(impl->ctx));
  // EPSG:4326 is latitude first; maps and RFC 7946 want longitude first.
  impl->pj = proj_normalize_for_visualization(impl->ctx, raw);
  proj_destroy(raw);
  if (!impl->pj)
    throw core::Error("geo", "cannot use projParameter '" + proj_parameter + "': " + projError(impl->ctx));
  impl->offset = net_offset_m;
  return GeoReference(std::move(impl), "projParameter " + proj_parameter + ", netOffset " + fmt(net_offset_m.x()) +
                                           "," + fmt(net_offset_m.y()));
}

GeoReference GeoReference::tangentPlane(const config::GeoConfig& geo) {
  auto impl = std::make_shared<Impl>();
  impl->ctx = proj_context_create();
  const std::string at = " +lon_0=" + fmt(geo.origin_lon_deg) + " +lat_0=" + fmt(geo.origin_lat_deg);
  // East/north/up on the plane -> geocentric -> geodetic (radians) -> degrees.
  const std::string def = "+proj=pipeline +step +inv +proj=topocentric +ellps=WGS84 +h_0=0" + at +
                          " +step +inv +proj=cart +ellps=WGS84 +step +proj=unitconvert +xy_in=rad +xy_out=deg";
  impl->pj = proj_create(impl->ctx, def.c_str());
  if (!impl->pj) throw core::Error("geo", "cannot build the tangent plane '" + def + "': " + projError(impl->ctx));
  const double h = geo.heading_deg * std::numbers::pi / 180.0;
  impl->cos_h = std::cos(h), impl->sin_h = std::sin(h);
  impl->topocentric = true;
  return GeoReference(std::move(impl), "tangent plane at lon " + fmt(geo.origin_lon_deg) + ", lat " +
                                           fmt(geo.origin_lat_deg) + ", net y axis bearing " + fmt(geo.heading_deg) +
                                           " deg (config geo.*)");
}

GeoReference GeoReference::forNet(const std::string& proj_parameter, const core::Vec2& net_offset_m,
                                  const config::GeoConfig& geo) {
  if (proj_parameter.empty() || proj_parameter == "!") return tangentPlane(geo);
  return projected(proj_parameter, net_offset_m);
}

core::Vec2 GeoReference::lonLat(const core::Vec2& net_m) const {
  const Impl& m = *impl_;
  PJ_COORD in;
  if (m.topocentric) {
    // Net +y points at bearing h: east = x cos h + y sin h, north = -x sin h + y cos h.
    in = proj_coord(net_m.x() * m.cos_h + net_m.y() * m.sin_h, -net_m.x() * m.sin_h + net_m.y() * m.cos_h, 0.0, 0.0);
  } else {
    const core::Vec2 p = net_m - m.offset;
    in = proj_coord(p.x(), p.y(), 0.0, 0.0);
  }
  // proj_trans is forward for the projected CRS -> EPSG:4326 pair and for the pipeline as written.
  const PJ_COORD out = proj_trans(m.pj, PJ_FWD, in);
  if (!std::isfinite(out.xy.x) || !std::isfinite(out.xy.y))
    throw core::Error("geo", "net point (" + fmt(net_m.x()) + ", " + fmt(net_m.y()) + ") has no longitude/latitude under " +
                                 description_);
  return {out.xy.x, out.xy.y};
}

}  // namespace shm::geo
