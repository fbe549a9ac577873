#include "deck/surface.hpp"

#include "core/error.hpp"
#include "core/rng.hpp"
#include "core/seed_mix.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace shm::deck {

using core::Polyline;
using core::Vec2;

namespace {

constexpr double kGround = 55.0;      // mean grey of the ground or water beside the deck
constexpr double kPaintTone = 232.0;  // lane paint
constexpr double kDash = 3.0, kGap = 9.0;           // m, lane dashes (3 m line, 9 m gap)
constexpr double kDashWidth = 0.15, kEdgeWidth = 0.2;  // m

// A smoothly interpolated lattice of random values `cell` m apart, evaluated row by row.
class ValueNoise {
public:
  ValueNoise(int w, int h, double res, double cell, double amplitude, core::Rng& rng)
      : gw_(int(std::ceil(w * res / cell)) + 2), col_(w), wx_(w), cell_(cell), res_(res) {
    const int gh = int(std::ceil(h * res / cell)) + 2;
    lattice_.resize(size_t(gw_) * gh);
    for (float& v : lattice_) v = float(amplitude * rng.uniform(-1.0, 1.0));
    for (int c = 0; c < w; ++c) split((c + 0.5) * res / cell, col_[c], wx_[c]);
  }

  /// Adds row `r` of the noise to `out` (width values).
  void addRow(int r, float* out) const {
    int iy;
    float fy;
    split((r + 0.5) * res_ / cell_, iy, fy);
    const float* a = &lattice_[size_t(iy) * gw_];
    const float* b = a + gw_;
    for (size_t c = 0; c < col_.size(); ++c) {
      const int ix = col_[c];
      const float fx = wx_[c];
      const float top = a[ix] + fx * (a[ix + 1] - a[ix]);
      const float bot = b[ix] + fx * (b[ix + 1] - b[ix]);
      out[c] += top + fy * (bot - top);
    }
  }

private:
  static void split(double u, int& i, float& f) {
    i = int(std::floor(u));
    const double t = u - i;
    f = float(t * t * (3.0 - 2.0 * t));  // smoothstep: no creases along lattice lines
  }

  int gw_;
  std::vector<int> col_;
  std::vector<float> wx_;
  double cell_, res_;
  std::vector<float> lattice_;
};

Polyline offset(const Polyline& line, double d) {  // + = left of the direction of travel
  Polyline out;
  for (size_t i = 0; i < line.size(); ++i) {
    Vec2 n(0, 0);
    if (i > 0) n += (line[i] - line[i - 1]).normalized();
    if (i + 1 < line.size()) n += (line[i + 1] - line[i]).normalized();
    n = n.norm() > 0.0 ? Vec2(-n.y(), n.x()).normalized() : Vec2(0, 0);
    out.push_back(line[i] + n * d);
  }
  return out;
}

std::vector<Polyline> dashes(const Polyline& line) {
  std::vector<Polyline> out;
  double s = 0.0;  // arc length at the start of the current segment
  for (size_t i = 1; i < line.size(); ++i) {
    const Vec2 a = line[i - 1], d = line[i] - a;
    const double len = d.norm();
    if (len <= 0.0) continue;
    // Dash k covers [k * period, k * period + kDash) in arc length.
    const double period = kDash + kGap;
    for (double k = std::floor(s / period); k * period < s + len; k += 1.0) {
      const double t0 = std::max(0.0, k * period - s), t1 = std::min(len, k * period + kDash - s);
      if (t1 > t0) out.push_back({a + d * (t0 / len), a + d * (t1 / len)});
    }
    s += len;
  }
  return out;
}

int laneIndex(const std::string& id) {
  const auto p = id.rfind('_');
  if (p == std::string::npos) return 0;
  try {
    return std::stoi(id.substr(p + 1));
  } catch (const std::exception&) {
    return 0;
  }
}

Stroke paintLine(const Polyline& l, double width) {
  return Stroke{l, std::vector<double>(l.size(), width), kPaintTone, 0.85};
}

}  // namespace

double textureResolution(const config::DeckConfig& deck, const Camera& camera) {
  return deck.resolution_m > 0.0 ? deck.resolution_m : camera.gsd_m;
}

std::vector<Marking> laneMarkings(const core::BridgeGeometry& g) {
  std::map<std::string, std::vector<const core::LaneShape*>> edges;
  for (const core::LaneShape& l : g.lanes) edges[l.edge].push_back(&l);
  std::vector<Marking> out;
  for (auto& [edge, lanes] : edges) {
    std::sort(lanes.begin(), lanes.end(), [](auto* a, auto* b) { return laneIndex(a->id) < laneIndex(b->id); });
    Marking m;
    for (size_t i = 0; i < lanes.size(); ++i) {
      Polyline centre;
      for (const Vec2& p : lanes[i]->shape) centre.push_back(g.frame.toLocal(p));
      if (centre.size() < 2) continue;
      const double half = 0.5 * lanes[i]->width;
      // SUMO's lane 0 is the rightmost: its right side is the edge line, and the left side of
      // the last lane borders the median or the opposite direction.
      if (i == 0) m.strokes.push_back(paintLine(offset(centre, -half), kEdgeWidth));
      if (i + 1 == lanes.size())
        m.strokes.push_back(paintLine(offset(centre, half), kEdgeWidth));
      else
        for (const Polyline& d : dashes(offset(centre, half))) m.strokes.push_back(paintLine(d, kDashWidth));
    }
    out.push_back(std::move(m));
  }
  return out;
}

DeckTexture renderDeckTexture(const DeckModel& model, const GroundTruth& truth, double res, std::uint64_t seed,
                              const config::LimitsConfig& limits) {
  if (!(res > 0.0)) throw core::Error("deck", "texture resolution must be positive, got " + std::to_string(res));
  core::requireDeckRaster(model.geometry, res, sizeof(std::uint8_t), limits.max_raster_mb, "deck", "deck texture",
                          "the texture pixel (deck.resolution_m, 0 = the camera GSD)");
  DeckTexture t;
  t.on_deck = core::deckAreaMask(model.geometry, res);
  const int w = t.on_deck.width, h = t.on_deck.height;
  t.grey = core::Raster<std::uint8_t>(w, h, res);

  core::Rng rng(seed);
  // Concrete: blotches of a few metres, trowel marks of ~1 m, grain of ~0.4 m (grey levels).
  const ValueNoise coarse(w, h, res, 8.0, 12.0, rng), mid(w, h, res, 2.0, 7.0, rng), fine(w, h, res, 0.4, 5.0, rng);
  // Illumination: a cloud-and-sun field over ~150 m, as a factor on the finished surface.
  const ValueNoise light(w, h, res, 150.0, 0.12, rng);
  const std::uint64_t grainSeed = rng.next();
  std::vector<float> row(w);
  for (int r = 0; r < h; ++r) {
    std::fill(row.begin(), row.end(), 0.0f);
    coarse.addRow(r, row.data());
    mid.addRow(r, row.data());
    fine.addRow(r, row.data());
    std::uint8_t* out = &t.grey.at(r, 0);
    const std::uint8_t* deck = &t.on_deck.at(r, 0);
    for (int c = 0; c < w; ++c) {
      const std::uint64_t hsh = core::splitmix64(grainSeed ^ (std::uint64_t(r) * w + c));
      const double grain = double(hsh & 0xFF) / 255.0 * 8.0 - 4.0;
      // Aggregate speckle: 3 % of pixels show a stone, light or dark.
      double stone = 0.0;
      if (((hsh >> 8) & 0xFFFF) < 0.03 * 65536) stone = ((hsh >> 24) & 1 ? 1.0 : -1.0) * (18.0 + double((hsh >> 32) & 0x1F));
      const double v = deck[c] ? kConcreteGrey + row[c] + grain + stone : kGround + 0.5 * row[c] + grain;
      out[c] = std::uint8_t(std::clamp(v, 0.0, 255.0));
    }
  }
  for (const Marking& m : laneMarkings(model.geometry)) paint(t.grey, m);
  for (const FalseCrack& f : truth.false_cracks) paint(t.grey, f.marking);
  for (const Crack& c : truth.cracks) paint(t.grey, c.marking);

  for (int r = 0; r < h; ++r) {
    std::fill(row.begin(), row.end(), 0.0f);
    light.addRow(r, row.data());
    std::uint8_t* out = &t.grey.at(r, 0);
    for (int c = 0; c < w; ++c) out[c] = std::uint8_t(std::clamp(out[c] * (1.0f + row[c]), 0.0f, 255.0f));
  }
  return t;
}

}  // namespace shm::deck
