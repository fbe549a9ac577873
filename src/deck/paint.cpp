#include "deck/paint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shm::deck {

using core::Polygon;
using core::Vec2;

Vec2 rotate(const Vec2& p, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * p.x() - s * p.y(), s * p.x() + c * p.y()};
}

Marking transformed(const Marking& m, const Vec2& offset, double angle) {
  Marking out = m;
  for (Stroke& s : out.strokes)
    for (Vec2& p : s.centre) p = rotate(p, angle) + offset;
  for (Fill& f : out.fills)
    for (Vec2& p : f.outline) p = rotate(p, angle) + offset;
  return out;
}

namespace {

// Accumulates the largest opacity per pixel over a pixel window, so overlapping pieces of one
// marking (segment quads, joint wedges) blend once.
class CoverWindow {
public:
  CoverWindow(const std::vector<Vec2>& pts, double margin, int w, int h, double res) : w_(w), h_(h), res_(res) {
    const auto [lo, hi] = core::bounds(pts);
    c0_ = std::max(0, int(std::floor((lo.x() - margin) / res)) - 1);
    r0_ = std::max(0, int(std::floor((lo.y() - margin) / res)) - 1);
    const int c1 = std::min(w - 1, int(std::ceil((hi.x() + margin) / res)) + 1);
    const int r1 = std::min(h - 1, int(std::ceil((hi.y() + margin) / res)) + 1);
    bw_ = std::max(0, c1 - c0_ + 1);
    bh_ = std::max(0, r1 - r0_ + 1);
    alpha_.assign(size_t(bw_) * bh_, 0.0f);
  }

  void add(const Polygon& poly, float alpha) {
    if (bw_ == 0 || bh_ == 0) return;
    core::forEachPixelIn(poly, w_, h_, res_, [&](int r, int c) {
      float& a = alpha_[size_t(r - r0_) * bw_ + (c - c0_)];
      a = std::max(a, alpha);
    });
  }

  std::vector<PixelCover> pixels() const {
    std::vector<PixelCover> out;
    for (int r = 0; r < bh_; ++r)
      for (int c = 0; c < bw_; ++c)
        if (const float a = alpha_[size_t(r) * bw_ + c]; a > 0.0f) out.push_back({r + r0_, c + c0_, a});
    return out;
  }

private:
  int w_, h_;
  double res_;
  int r0_ = 0, c0_ = 0, bw_ = 0, bh_ = 0;
  std::vector<float> alpha_;
};


// A marking as segments with a half width each (fill edges have none), for clearance.
struct Piece {
  Vec2 a, b;
  double half;
};

std::vector<Piece> pieces(const Marking& m) {
  std::vector<Piece> out;
  for (const Stroke& s : m.strokes) {
    for (size_t i = 1; i < s.centre.size(); ++i)
      out.push_back({s.centre[i - 1], s.centre[i], 0.5 * std::max(s.widths[i - 1], s.widths[i])});
    if (s.centre.size() == 1) out.push_back({s.centre[0], s.centre[0], 0.5 * s.widths[0]});
  }
  for (const Fill& f : m.fills)
    for (size_t i = 0, n = f.outline.size(); i < n; ++i) out.push_back({f.outline[i], f.outline[(i + 1) % n], 0.0});
  return out;
}

bool insideAnyFill(const Marking& m, const Vec2& p) {
  return std::any_of(m.fills.begin(), m.fills.end(), [&](const Fill& f) { return core::contains(f.outline, p); });
}

}  // namespace

std::vector<PixelCover> strokePixels(const Stroke& s, int w, int h, double res) {
  const size_t n = s.centre.size();
  if (n == 0) return {};
  double maxHalf = 0.0;
  for (double wd : s.widths) maxHalf = std::max(maxHalf, 0.5 * std::max(wd, res));
  CoverWindow win(s.centre, maxHalf, w, h, res);
  auto drawn = [&](size_t i) { return std::max(s.widths[i], res); };
  for (size_t i = 1; i < n; ++i) {
    const Vec2 d = s.centre[i] - s.centre[i - 1];
    const double len = d.norm();
    if (len <= 0.0) continue;
    const Vec2 nrm = Vec2(-d.y(), d.x()) / len;
    const Vec2 n0 = nrm * (0.5 * drawn(i - 1)), n1 = nrm * (0.5 * drawn(i));
    const float a = float(s.alpha * std::min(1.0, (s.widths[i - 1] + s.widths[i]) / (drawn(i - 1) + drawn(i))));
    win.add({s.centre[i - 1] - n0, s.centre[i] - n1, s.centre[i] + n1, s.centre[i - 1] + n0}, a);
    if (i + 1 < n) {  // wedges at the joint so a bend leaves no notch
      const Vec2 e = s.centre[i + 1] - s.centre[i];
      if (e.norm() <= 0.0) continue;
      const Vec2 m1 = Vec2(-e.y(), e.x()) / e.norm() * (0.5 * drawn(i));
      win.add({s.centre[i], s.centre[i] + n1, s.centre[i] + m1}, a);
      win.add({s.centre[i], s.centre[i] - m1, s.centre[i] - n1}, a);
    }
  }
  return win.pixels();
}

std::vector<PixelCover> fillPixels(const Fill& f, int w, int h, double res) {
  if (f.outline.size() < 3) return {};
  CoverWindow win(f.outline, 0.0, w, h, res);
  win.add(f.outline, float(f.alpha));
  return win.pixels();
}

namespace {

template <typename Fn>
void forEachCover(const Marking& m, int w, int h, double res, Fn&& fn) {
  for (const Fill& f : m.fills)
    for (const PixelCover& p : fillPixels(f, w, h, res)) fn(p, f.tone);
  for (const Stroke& s : m.strokes)
    for (const PixelCover& p : strokePixels(s, w, h, res)) fn(p, s.tone);
}

}  // namespace

std::vector<PaintedPixel> paintedPixels(const Marking& m, int w, int h, double res) {
  std::vector<PaintedPixel> out;
  forEachCover(m, w, h, res, [&](const PixelCover& p, double tone) { out.push_back({p.row, p.col, p.alpha, tone}); });
  return out;
}

std::uint8_t blend(std::uint8_t v, float alpha, double tone) {
  return std::uint8_t(std::clamp(std::lround(v + alpha * (tone - v)), 0L, 255L));
}

void paint(core::Raster<std::uint8_t>& grey, const Marking& m) {
  forEachCover(m, grey.width, grey.height, grey.resolution, [&](const PixelCover& p, double tone) {
    std::uint8_t& v = grey.at(p.row, p.col);
    v = blend(v, p.alpha, tone);
  });
}

size_t markPixels(core::Mask& mask, const Marking& m, std::uint8_t value) {
  size_t n = 0;
  forEachCover(m, mask.width, mask.height, mask.resolution, [&](const PixelCover& p, double) {
    n += mask.at(p.row, p.col) != value;
    mask.at(p.row, p.col) = value;
  });
  return n;
}

std::vector<Vec2> outlinePoints(const Marking& m) {
  std::vector<Vec2> out;
  for (const Stroke& s : m.strokes) {
    for (size_t i = 0; i < s.centre.size(); ++i) {
      const Vec2 d = s.centre[std::min(i + 1, s.centre.size() - 1)] - s.centre[i > 0 ? i - 1 : 0];
      const Vec2 nrm = d.norm() > 0.0 ? Vec2(-d.y(), d.x()) / d.norm() : Vec2(0, 0);
      out.push_back(s.centre[i] + nrm * (0.5 * s.widths[i]));
      out.push_back(s.centre[i] - nrm * (0.5 * s.widths[i]));
    }
  }
  for (const Fill& f : m.fills) out.insert(out.end(), f.outline.begin(), f.outline.end());
  return out;
}

double clearance(const Marking& a, const Marking& b) {
  const std::vector<Piece> pa = pieces(a), pb = pieces(b);
  // A marking lying wholly inside the other's fill has no edge near it but still overlaps.
  for (const Piece& p : pa)
    if (insideAnyFill(b, p.a)) return 0.0;
  for (const Piece& p : pb)
    if (insideAnyFill(a, p.a)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (const Piece& p : pa)
    for (const Piece& q : pb) best = std::min(best, core::segmentDistance(p.a, p.b, q.a, q.b) - p.half - q.half);
  return std::max(0.0, best);
}

double distanceTo(const core::Polyline& line, const Vec2& p) {
  if (line.size() == 1) return (line[0] - p).norm();
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < line.size(); ++i) best = std::min(best, core::pointSegmentDistance(p, line[i - 1], line[i]));
  return best;
}

}  // namespace shm::deck
