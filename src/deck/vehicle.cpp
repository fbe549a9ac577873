#include "deck/vehicle.hpp"

#include <algorithm>
#include <cctype>

namespace shm::deck {

using core::OrientedBox;
using core::Vec2;

namespace {

// Sun towards -x, -y at ~55 deg elevation: a 1.5 m tall car casts ~1 m of shadow.
const Vec2 kShadowPerMetre(0.55, 0.45);
constexpr double kShadowFactor = 0.55;  // deck brightness left in shadow

double heightOf(VehicleKind k) {
  switch (k) {
    case VehicleKind::Car: return 1.5;
    case VehicleKind::Van: return 2.2;
    case VehicleKind::Truck: return 3.6;
    case VehicleKind::Bus: return 3.2;
  }
  return 1.5;
}

// A rectangle on the vehicle: from `back` to `front` along it (m from the centre, + = forward),
// `across` of its width, centred `side` (fraction of width, + = left).
struct Part {
  double back, front, across, side;
  int tone;  // grey; < 0 = the body grey plus -tone - 1 (a shade of the paint)
};

std::vector<Part> partsOf(VehicleKind k, double L) {
  const double h = 0.5 * L;
  switch (k) {
    case VehicleKind::Car:
      return {{0.08 * L, 0.26 * L, 0.84, 0, 35}, {-0.40 * L, -0.30 * L, 0.80, 0, 45}, {-0.30 * L, 0.08 * L, 0.80, 0, -16}};
    case VehicleKind::Van:
      return {{0.28 * L, 0.40 * L, 0.86, 0, 35}, {-0.30 * L, 0.28 * L, 0.86, 0, -11}};
    case VehicleKind::Truck:
      return {{h - 2.3, h, 0.95, 0, -1}, {h - 0.8, h - 0.35, 0.85, 0, 35}, {-h, h - 2.6, 1.0, 0, 195}, {h - 2.6, h - 2.3, 0.6, 0, 40}};
    case VehicleKind::Bus:
      return {{h - 1.2, h - 0.3, 0.9, 0, 35}, {-h + 0.5, h - 1.6, 0.10, 0.42, 40}, {-h + 0.5, h - 1.6, 0.10, -0.42, 40},
              {-0.15 * L, 0.05 * L, 0.45, 0, 215}};
  }
  return {};
}

OrientedBox shadowOf(const VehicleView& v) {
  OrientedBox s = v.box;
  s.center += kShadowPerMetre * heightOf(v.kind);
  return s;
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Convex hull, counter-clockwise (Andrew's monotone chain).
core::Polygon convexHull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (pts.size() < 3) return core::Polygon(pts.begin(), pts.end());
  core::Polygon h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

core::Polygon shifted(const OrientedBox& b, const Vec2& origin) {
  const auto c = b.corners();
  core::Polygon p;
  for (const Vec2& v : c) p.push_back(v - origin);
  return p;
}

}  // namespace

VehicleKind vehicleKind(const std::string& type) {
  std::string t = type;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
  auto has = [&](const char* s) { return t.find(s) != std::string::npos; };
  if (has("truck") || has("trailer") || has("lorry")) return VehicleKind::Truck;
  if (has("bus") || has("coach")) return VehicleKind::Bus;
  if (has("van") || has("delivery")) return VehicleKind::Van;
  return VehicleKind::Car;
}

std::uint8_t bodyGreyFor(const std::string& id) {
  static constexpr std::uint8_t kPalette[] = {228, 228, 190, 190, 135, 40, 40, 95, 75};  // by colour share
  std::uint32_t h = 2166136261u;  // FNV-1a
  for (unsigned char ch : id) h = (h ^ ch) * 16777619u;
  return kPalette[h % std::size(kPalette)];
}

std::vector<OrientedBox> footprints(const std::vector<VehicleView>& vehicles) {
  std::vector<OrientedBox> out;
  for (const VehicleView& v : vehicles) out.push_back(v.box);
  return out;
}

core::Polygon drawnExtent(const VehicleView& v, double margin_m) {
  // Both boxes grown by the margin on every side: their hull is the extent pushed out by at
  // least the margin everywhere (a little more at the corners).
  const double m = std::max(0.0, margin_m);
  std::vector<Vec2> pts;
  for (OrientedBox b : {v.box, shadowOf(v)}) {
    b.length += 2.0 * m;
    b.width += 2.0 * m;
    for (const Vec2& c : b.corners()) pts.push_back(c);
  }
  return convexHull(std::move(pts));
}

size_t markDrawnExtents(core::Mask& mask, const std::vector<VehicleView>& vehicles, const Vec2& origin, double gsd,
                        double margin_m) {
  size_t n = 0;
  for (const VehicleView& v : vehicles) {
    core::Polygon p = drawnExtent(v, margin_m);
    for (Vec2& q : p) q -= origin;
    core::forEachPixelIn(p, mask.width, mask.height, gsd, [&](int r, int c) {
      n += mask.at(r, c) == 0;
      mask.at(r, c) = 1;
    });
  }
  return n;
}

void drawVehicles(Image& frame, core::Mask& occlusion, const std::vector<VehicleView>& vehicles, const Vec2& origin,
                  double gsd) {
  const int w = frame.width, h = frame.height;
  for (const VehicleView& v : vehicles) {
    core::forEachPixelIn(shifted(shadowOf(v), origin), w, h, gsd, [&](int r, int c) {
      frame.at(r, c) = std::uint8_t(frame.at(r, c) * kShadowFactor);
    });
  }
  for (const VehicleView& v : vehicles) {
    core::forEachPixelIn(shifted(v.box, origin), w, h, gsd, [&](int r, int c) {
      frame.at(r, c) = v.body_grey;
      occlusion.at(r, c) = 1;
    });
    const Vec2 fwd = core::direction(v.box.heading), left(-fwd.y(), fwd.x());
    for (const Part& p : partsOf(v.kind, v.box.length)) {
      const OrientedBox b{v.box.center + fwd * (0.5 * (p.back + p.front)) + left * (p.side * v.box.width),
                          p.front - p.back, p.across * v.box.width, v.box.heading};
      const std::uint8_t tone =
          p.tone >= 0 ? std::uint8_t(p.tone) : std::uint8_t(std::clamp(int(v.body_grey) + (-p.tone - 1), 0, 255));
      // Parts stay on the body even for odd sizes (a 4 m "truck"): only body pixels take them.
      core::forEachPixelIn(shifted(b, origin), w, h, gsd, [&](int r, int c) {
        if (occlusion.at(r, c)) frame.at(r, c) = tone;
      });
    }
  }
}

}  // namespace shm::deck
