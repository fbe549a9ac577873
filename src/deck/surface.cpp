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

// A smoothly interpolated lattice of random values `cell` m apart over a w x h px raster,
// evaluated a row piece at a time. The lattice is drawn anew for each episode.
class ValueNoise {
public:
  ValueNoise() = default;
  ValueNoise(int w, int h, double res, double cell, double amplitude)
      : gw_(int(std::ceil(w * res / cell)) + 2), gh_(int(std::ceil(h * res / cell)) + 2), col_(w), wx_(w), cell_(cell),
        res_(res), amplitude_(amplitude) {
    lattice_.resize(size_t(gw_) * gh_);
    for (int c = 0; c < w; ++c) split((c + 0.5) * res / cell, col_[c], wx_[c]);
  }

  void draw(core::Rng& rng) {
    for (float& v : lattice_) v = float(amplitude_ * rng.uniform(-1.0, 1.0));
  }

  /// Adds columns [c0, c1) of row `r` of the noise to out[0 .. c1 - c0).
  void addRow(int r, int c0, int c1, float* out) const {
    int iy;
    float fy;
    split((r + 0.5) * res_ / cell_, iy, fy);
    const float* a = &lattice_[size_t(iy) * gw_];
    const float* b = a + gw_;
    for (int c = c0; c < c1; ++c) {
      const int ix = col_[size_t(c)];
      const float fx = wx_[size_t(c)];
      const float top = a[ix] + fx * (a[ix + 1] - a[ix]);
      const float bot = b[ix] + fx * (b[ix + 1] - b[ix]);
      out[c - c0] += top + fy * (bot - top);
    }
  }

  /// The noise at deck point (x, y), m, as addRow gives it at a pixel centre there; clamped to the lattice.
  float at(double x, double y) const {
    int ix, iy;
    float fx, fy;
    split(std::clamp(x / cell_, 0.0, gw_ - 1.001), ix, fx);
    split(std::clamp(y / cell_, 0.0, gh_ - 1.001), iy, fy);
    const float* a = &lattice_[size_t(iy) * gw_];
    const float* b = a + gw_;
    const float top = a[ix] + fx * (a[ix + 1] - a[ix]);
    const float bot = b[ix] + fx * (b[ix + 1] - b[ix]);
    return top + fy * (bot - top);
  }

private:
  static void split(double u, int& i, float& f) {
    i = int(std::floor(u));
    const double t = u - i;
    f = float(t * t * (3.0 - 2.0 * t));  // smoothstep: no creases along lattice lines
  }

  int gw_ = 0, gh_ = 0;
  std::vector<int> col_;
  std::vector<float> wx_;
  double cell_ = 1.0, res_ = 1.0, amplitude_ = 0.0;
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

constexpr int kTilePx = 128;  // a 512 px frame reads 16-25 tiles

// Grey of one pixel before paint and light: concrete on the deck, ground beside it, with the
// noise `n` and the pixel's grain and aggregate drawn from its hash.
double surfaceGrey(bool deck, float n, std::uint64_t hsh) {
  const double grain = double(hsh & 0xFF) / 255.0 * 8.0 - 4.0;
  // Aggregate speckle: 3 % of pixels show a stone, light or dark.
  double stone = 0.0;
  if (((hsh >> 8) & 0xFFFF) < 0.03 * 65536) stone = ((hsh >> 24) & 1 ? 1.0 : -1.0) * (18.0 + double((hsh >> 32) & 0x1F));
  return deck ? kConcreteGrey + n + grain + stone : kGround + 0.5 * n + grain;
}

// A marking with the bounds of its painted outline, m.
struct BoundedMarking {
  Marking marking;
  Vec2 lo, hi;
};

BoundedMarking bounded(const Marking& m) {
  const std::vector<Vec2> pts = outlinePoints(m);
  if (pts.empty()) return {m, Vec2(1, 1), Vec2(0, 0)};
  const auto [lo, hi] = core::bounds(pts);
  return {m, lo, hi};
}

struct DeckTexture::Painter {
  core::Raster<std::uint8_t> grey;
  core::Mask on_deck;
  int tiles_x = 0;  // tiles per raster row
  // Concrete: blotches of a few metres, trowel marks of ~1 m, grain of ~0.4 m (grey levels).
  // Illumination: a cloud-and-sun field over ~150 m, as a factor on the finished surface.
  ValueNoise coarse, mid, fine, light;
  std::uint64_t grain_seed = 0;
  bool begun = false;
  std::vector<std::vector<PaintedPixel>> lanes;     ///< per tile: the deck's lane paint
  std::vector<std::vector<PaintedPixel>> features;  ///< per tile: the episode's false cracks, then cracks
  std::vector<BoundedMarking> marks;                ///< the lane paint, then the episode's features, for close-ups
  size_t lane_marks = 0;                            ///< of marks, the lane paint's
  std::vector<char> drawn;                          ///< per tile
  std::vector<float> row;

  void add(std::vector<std::vector<PaintedPixel>>& tiles, const Marking& m) const {
    for (const PaintedPixel& p : paintedPixels(m, grey.width, grey.height, grey.resolution))
      tiles[size_t(p.row / kTilePx) * tiles_x + p.col / kTilePx].push_back(p);
  }

  // Concrete or ground, then the paint in the order it was laid, then the light: each step is
  // per pixel, so a tile drawn alone equals the same pixels of the image drawn whole.
  void drawTile(int tile) {
    const int r0 = (tile / tiles_x) * kTilePx, c0 = (tile % tiles_x) * kTilePx;
    const int r1 = std::min(grey.height, r0 + kTilePx), c1 = std::min(grey.width, c0 + kTilePx);
    const int w = grey.width;
    for (int r = r0; r < r1; ++r) {
      std::fill(row.begin(), row.end(), 0.0f);
      coarse.addRow(r, c0, c1, row.data());
      mid.addRow(r, c0, c1, row.data());
      fine.addRow(r, c0, c1, row.data());
      std::uint8_t* out = &grey.at(r, 0);
      const std::uint8_t* deck = &on_deck.at(r, 0);
      for (int c = c0; c < c1; ++c) {
        const std::uint64_t hsh = core::splitmix64(grain_seed ^ (std::uint64_t(r) * w + c));
        out[c] = std::uint8_t(std::clamp(surfaceGrey(deck[c] != 0, row[size_t(c - c0)], hsh), 0.0, 255.0));
      }
    }
    for (const auto* layer : {&lanes[size_t(tile)], &features[size_t(tile)]})
      for (const PaintedPixel& p : *layer) grey.at(p.row, p.col) = blend(grey.at(p.row, p.col), p.alpha, p.tone);
    for (int r = r0; r < r1; ++r) {
      std::fill(row.begin(), row.end(), 0.0f);
      light.addRow(r, c0, c1, row.data());
      std::uint8_t* out = &grey.at(r, 0);
      for (int c = c0; c < c1; ++c) out[c] = std::uint8_t(std::clamp(out[c] * (1.0f + row[size_t(c - c0)]), 0.0f, 255.0f));
    }
    drawn[size_t(tile)] = 1;
  }
};

DeckTexture::DeckTexture() : painter_(std::make_unique<Painter>()) {}
DeckTexture::DeckTexture(DeckTexture&&) noexcept = default;
DeckTexture& DeckTexture::operator=(DeckTexture&&) noexcept = default;
DeckTexture::~DeckTexture() = default;

DeckTexture::DeckTexture(const DeckModel& model, double res, const config::LimitsConfig& limits)
    : painter_(std::make_unique<Painter>()) {
  if (!(res > 0.0)) throw core::Error("deck", "texture resolution must be positive, got " + std::to_string(res));
  core::requireDeckRaster(model.geometry, res, sizeof(std::uint8_t), limits.max_raster_mb, "deck", "deck texture",
                          "the texture pixel (deck.resolution_m, 0 = the camera GSD)");
  Painter& p = *painter_;
  p.on_deck = core::deckAreaMask(model.geometry, res);
  const int w = p.on_deck.width, h = p.on_deck.height;
  p.grey = core::Raster<std::uint8_t>(w, h, res);
  p.tiles_x = (w + kTilePx - 1) / kTilePx;
  const size_t tiles = size_t(p.tiles_x) * size_t((h + kTilePx - 1) / kTilePx);
  p.coarse = ValueNoise(w, h, res, 8.0, 12.0);
  p.mid = ValueNoise(w, h, res, 2.0, 7.0);
  p.fine = ValueNoise(w, h, res, 0.4, 5.0);
  p.light = ValueNoise(w, h, res, 150.0, 0.12);
  p.lanes.resize(tiles);
  p.features.resize(tiles);
  p.drawn.assign(tiles, 0);
  p.row.resize(kTilePx);
  for (const Marking& m : laneMarkings(model.geometry)) {
    p.add(p.lanes, m);
    p.marks.push_back(bounded(m));
  }
  p.lane_marks = p.marks.size();
}

void DeckTexture::begin(const GroundTruth& truth, std::uint64_t seed) {
  Painter& p = *painter_;
  core::Rng rng(seed);
  p.coarse.draw(rng);
  p.mid.draw(rng);
  p.fine.draw(rng);
  p.light.draw(rng);
  p.grain_seed = rng.next();
  for (auto& tile : p.features) tile.clear();
  p.marks.resize(p.lane_marks);
  for (const FalseCrack& f : truth.false_cracks) p.add(p.features, f.marking), p.marks.push_back(bounded(f.marking));
  for (const Crack& c : truth.cracks) p.add(p.features, c.marking), p.marks.push_back(bounded(c.marking));
  std::fill(p.drawn.begin(), p.drawn.end(), 0);
  p.begun = true;
}

const core::Raster<std::uint8_t>& DeckTexture::grey(const PixelBox& box) const {
  Painter& p = *painter_;
  const int r0 = std::max(0, box.row0), c0 = std::max(0, box.col0);
  const int r1 = std::min(p.grey.height, box.row1), c1 = std::min(p.grey.width, box.col1);
  if (r0 >= r1 || c0 >= c1) return p.grey;
  if (!p.begun) throw core::Error("deck", "the deck texture was read before an episode began it");
  for (int ty = r0 / kTilePx; ty <= (r1 - 1) / kTilePx; ++ty)
    for (int tx = c0 / kTilePx; tx <= (c1 - 1) / kTilePx; ++tx)
      if (const int t = ty * p.tiles_x + tx; !p.drawn[size_t(t)]) p.drawTile(t);
  return p.grey;
}

void DeckTexture::drawPatch(const core::Vec2& origin, core::Raster<std::uint8_t>& out) const {
  const Painter& p = *painter_;
  if (!p.begun) throw core::Error("deck", "the deck texture was read before an episode began it");
  const int w = out.width, h = out.height;
  const double res = out.resolution, tres = p.grey.resolution;
  // The grain hashes the fine pixel's index on the deck, so close-ups that overlap agree.
  const std::int64_t gx0 = std::int64_t(std::llround(origin.x() / res)), gy0 = std::int64_t(std::llround(origin.y() / res));
  for (int r = 0; r < h; ++r) {
    const double y = origin.y() + (r + 0.5) * res;
    const int tr = int(std::floor(y / tres));
    for (int c = 0; c < w; ++c) {
      const double x = origin.x() + (c + 0.5) * res;
      const int tc = int(std::floor(x / tres));
      const bool deck = tr >= 0 && tc >= 0 && tr < p.on_deck.height && tc < p.on_deck.width && p.on_deck.at(tr, tc) != 0;
      const float n = p.coarse.at(x, y) + p.mid.at(x, y) + p.fine.at(x, y);
      const std::uint64_t cell = (std::uint64_t(gy0 + r) << 32) ^ std::uint64_t(std::uint32_t(gx0 + c));
      const std::uint64_t hsh = core::splitmix64(p.grain_seed ^ 0xC105EC105EULL ^ cell);
      out.at(r, c) = std::uint8_t(std::clamp(surfaceGrey(deck, n, hsh), 0.0, 255.0));
    }
  }
  const Vec2 hi = origin + Vec2(w * res, h * res);
  for (const BoundedMarking& b : p.marks) {
    if (b.hi.x() < origin.x() || b.lo.x() > hi.x() || b.hi.y() < origin.y() || b.lo.y() > hi.y()) continue;
    for (const PaintedPixel& px : paintedPixels(transformed(b.marking, -origin, 0.0), w, h, res))
      out.at(px.row, px.col) = blend(out.at(px.row, px.col), px.alpha, px.tone);
  }
  for (int r = 0; r < h; ++r) {
    const double y = origin.y() + (r + 0.5) * res;
    for (int c = 0; c < w; ++c) {
      const float l = p.light.at(origin.x() + (c + 0.5) * res, y);
      out.at(r, c) = std::uint8_t(std::clamp(out.at(r, c) * (1.0f + l), 0.0f, 255.0f));
    }
  }
}

const core::Raster<std::uint8_t>& DeckTexture::grey() const { return grey(PixelBox{0, 0, height(), width()}); }
const core::Mask& DeckTexture::onDeck() const { return painter_->on_deck; }
int DeckTexture::width() const { return painter_->grey.width; }
int DeckTexture::height() const { return painter_->grey.height; }
double DeckTexture::resolution() const { return painter_->grey.resolution; }

DeckTexture renderDeckTexture(const DeckModel& model, const GroundTruth& truth, double res, std::uint64_t seed,
                              const config::LimitsConfig& limits) {
  DeckTexture t(model, res, limits);
  t.begin(truth, seed);
  return t;
}

}  // namespace shm::deck
