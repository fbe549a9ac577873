#include "deck/crack.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shm::deck {

using core::Polyline;
using core::Vec2;

namespace {

constexpr double kStepM = 0.25;       // spine sampling step: a jag every ~1.3 texture pixels
constexpr double kTipFraction = 0.2;  // width at the tips relative to the widest point

// A smooth polyline resampled to points every ~kStepM metres along it.
Polyline resample(const Polyline& line, double step) {
  const double total = core::length(line);
  const int n = std::max(2, int(std::ceil(total / step)) + 1);
  Polyline out;
  out.reserve(n);
  size_t seg = 1;
  double done = 0.0;  // length of segments before `seg`
  for (int k = 0; k < n; ++k) {
    const double s = total * k / (n - 1);
    while (seg + 1 < line.size() && done + (line[seg] - line[seg - 1]).norm() < s) {
      done += (line[seg] - line[seg - 1]).norm();
      ++seg;
    }
    const double len = (line[seg] - line[seg - 1]).norm();
    const double t = len > 0.0 ? std::clamp((s - done) / len, 0.0, 1.0) : 0.0;
    out.push_back(line[seg - 1] + t * (line[seg] - line[seg - 1]));
  }
  return out;
}

// The painted stroke over a spine: widths follow `profile` (0-1 of `width`, by arc fraction)
// times a random narrowing, and the centre wanders sideways by a bounded random walk so the
// edges are jagged. Jags never widen the crack beyond `width`.
Stroke jagged(const Polyline& spine, double width, double (*profile)(double), core::Rng& rng) {
  Stroke s;
  s.tone = kCrackTone;
  s.alpha = kCrackAlpha;
  const Polyline pts = resample(spine, kStepM);
  const double total = core::length(pts);
  const double maxShift = 0.25 * width + 0.05;  // m
  double shift = 0.0, along = 0.0;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (i > 0) along += (pts[i] - pts[i - 1]).norm();
    const Vec2 d = pts[std::min(i + 1, pts.size() - 1)] - pts[i > 0 ? i - 1 : 0];
    const Vec2 nrm = Vec2(-d.y(), d.x()) / d.norm();
    const bool tip = i == 0 || i + 1 == pts.size();  // tips stay on the spine's end points
    shift = tip ? 0.0 : std::clamp(shift + rng.uniform(-0.4, 0.4) * maxShift, -maxShift, maxShift);
    s.centre.push_back(pts[i] + nrm * shift);
    s.widths.push_back(width * profile(total > 0.0 ? along / total : 0.0) * rng.uniform(0.6, 1.0));
  }
  return s;
}

// Opening profile of a crack: widest in the middle, narrowing to both tips.
double bothTips(double f) { return kTipFraction + (1.0 - kTipFraction) * std::sin(M_PI * f); }
// A fork's branch: starts at the stem's width and closes towards its own tip.
double oneTip(double f) { return 1.0 - (1.0 - kTipFraction) * f; }

Polyline bezierLine(const std::array<Vec2, 4>& p, int n) {
  Polyline out;
  for (int k = 0; k <= n; ++k) out.push_back(bezierPoint(p, double(k) / n));
  return out;
}

}  // namespace

std::string toString(CrackKind kind) {
  switch (kind) {
    case CrackKind::Straight: return "straight";
    case CrackKind::Forked: return "forked";
    case CrackKind::Parabolic: return "parabolic";
    case CrackKind::SShaped: return "s_shaped";
    case CrackKind::FreeCurve: return "free_curve";
  }
  return "unknown";
}

CrackKind drawCrackKind(core::Rng& rng) {
  switch (rng.index(3)) {
    case 0: return CrackKind::Straight;
    case 1: return CrackKind::Forked;
    default: {
      const CrackKind curved[] = {CrackKind::Parabolic, CrackKind::SShaped, CrackKind::FreeCurve};
      return curved[rng.index(3)];
    }
  }
}

Vec2 bezierPoint(const std::array<Vec2, 4>& p, double t) {
  const double u = 1.0 - t;
  return u * u * u * p[0] + 3.0 * u * u * t * p[1] + 3.0 * u * t * t * p[2] + t * t * t * p[3];
}

Crack makeCrack(CrackKind kind, const config::CrackConfig& cfg, core::Rng& rng) {
  Crack c;
  c.kind = kind;
  const double len = rng.uniform(cfg.min_length_m, cfg.max_length_m);
  c.width_m = rng.uniform(std::min(cfg.min_width_m, cfg.max_width_m), cfg.max_width_m);
  switch (kind) {
    case CrackKind::Straight: {
      c.spine = {{Vec2(0, 0), Vec2(len, 0)}};
      c.marking.strokes = {jagged(c.spine[0], c.width_m, bothTips, rng)};
      break;
    }
    case CrackKind::Forked: {
      // The line crack takes 55-75 % of the length; the extension leaves it from a point in its
      // outer half at the fork angle, to either side.
      const double stem = len * rng.uniform(0.55, 0.75);
      const double at = stem * rng.uniform(0.5, 1.0);
      const double deg = rng.uniform(cfg.fork_min_deg, cfg.fork_max_deg);
      c.fork_angle_rad = deg * M_PI / 180.0;
      const double side = rng.bernoulli(0.5) ? 1.0 : -1.0;
      const Vec2 root(at, 0.0);
      c.spine = {{Vec2(0, 0), Vec2(stem, 0)}, {root, root + (len - stem) * core::direction(side * c.fork_angle_rad)}};
      const double rootWidth = c.width_m * bothTips(at / stem);
      c.marking.strokes = {jagged(c.spine[0], c.width_m, bothTips, rng),
                           jagged(c.spine[1], rootWidth, oneTip, rng)};
      break;
    }
    case CrackKind::Parabolic:
    case CrackKind::SShaped:
    case CrackKind::FreeCurve: {
      // Control points on a unit chord, then scaled so the curve's arc length is `len`.
      const double h = rng.uniform(0.15, 0.45) * (rng.bernoulli(0.5) ? 1.0 : -1.0);
      std::array<Vec2, 4> p{Vec2(0, 0), Vec2(1.0 / 3, h), Vec2(2.0 / 3, h), Vec2(1, 0)};
      if (kind == CrackKind::SShaped) p[2].y() = -h;
      if (kind == CrackKind::FreeCurve) {
        p[1] = Vec2(rng.uniform(-0.2, 0.8), rng.uniform(-0.6, 0.6));
        p[2] = Vec2(rng.uniform(0.2, 1.2), rng.uniform(-0.6, 0.6));
      }
      const double unitArc = core::length(bezierLine(p, 200));
      for (Vec2& q : p) q *= len / unitArc;
      c.bezier = p;
      c.spine = {bezierLine(p, std::max(16, int(len / kStepM)))};
      c.marking.strokes = {jagged(c.spine[0], c.width_m, bothTips, rng)};
      break;
    }
  }
  c.length_m = 0.0;
  for (const Polyline& l : c.spine) c.length_m += core::length(l);
  return c;
}

Crack placed(const Crack& crack, const Vec2& offset, double angle) {
  Crack c = crack;
  for (Polyline& l : c.spine)
    for (Vec2& p : l) p = rotate(p, angle) + offset;
  for (Vec2& p : c.bezier) p = rotate(p, angle) + offset;
  c.marking = transformed(crack.marking, offset, angle);
  return c;
}

double distanceTo(const Crack& crack, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Polyline& l : crack.spine) best = std::min(best, distanceTo(l, p));
  return best;
}

}  // namespace shm::deck
