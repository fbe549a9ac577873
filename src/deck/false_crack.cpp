#include "deck/false_crack.hpp"

#include "deck/crack.hpp"

#include <cmath>

namespace shm::deck {

using core::Polyline;
using core::Vec2;

namespace {

Stroke uniformStroke(const Polyline& centre, double width, double tone, double alpha) {
  return Stroke{centre, std::vector<double>(centre.size(), width), tone, alpha};
}

Polyline straight(const Vec2& a, const Vec2& b, int pieces) {
  Polyline out;
  for (int k = 0; k <= pieces; ++k) out.push_back(a + (b - a) * (double(k) / pieces));
  return out;
}

}  // namespace

std::string toString(FalseKind kind) {
  switch (kind) {
    case FalseKind::SealedCrack: return "sealed_crack";
    case FalseKind::ExpansionJoint: return "expansion_joint";
    case FalseKind::SkidMark: return "skid_mark";
    case FalseKind::Stain: return "stain";
    case FalseKind::Shadow: return "shadow";
    case FalseKind::PatchEdge: return "patch_edge";
    case FalseKind::WornMarking: return "worn_marking";
  }
  return "unknown";
}

FalseKind drawFalseKind(core::Rng& rng) { return FalseKind(rng.index(kFalseKindCount)); }

FalseCrack makeExpansionJoint(double length) {
  // Across the deck (local y), the gap edges 0.12 m either side of a bright steel strip.
  FalseCrack f;
  f.kind = FalseKind::ExpansionJoint;
  const Vec2 a(0, -0.5 * length), b(0, 0.5 * length);
  f.marking.fills.push_back({{a + Vec2(-0.12, 0), a + Vec2(0.12, 0), b + Vec2(0.12, 0), b + Vec2(-0.12, 0)}, 205.0, 0.8});
  for (double x : {-0.16, 0.16}) f.marking.strokes.push_back(uniformStroke(straight(a + Vec2(x, 0), b + Vec2(x, 0), 1), 0.08, 30.0, 0.9));
  f.lines = {straight(a, b, 1)};
  f.along_deck = true;
  return f;
}

FalseCrack makeFalseCrack(FalseKind kind, const config::CrackConfig& cfg, core::Rng& rng) {
  FalseCrack f;
  f.kind = kind;
  const double len = rng.uniform(cfg.min_length_m, cfg.max_length_m);
  switch (kind) {
    case FalseKind::SealedCrack: {
      // A real crack's path, but the sealant band is smooth and of even width.
      Crack shape = makeCrack(drawCrackKind(rng), cfg, rng);
      const double width = rng.uniform(0.15, 0.35);  // m, a sealant bead
      for (const Polyline& l : shape.spine) f.marking.strokes.push_back(uniformStroke(l, width, 22.0, 0.85));
      f.lines = shape.spine;
      break;
    }
    case FalseKind::ExpansionJoint: return makeExpansionJoint(len);
    case FalseKind::SkidMark: {
      // Two tyre tracks 1.6 m apart (a car's track width) along local x, with a slight swerve.
      const double bend = rng.uniform(-0.08, 0.08) * len;
      for (double y : {-0.8, 0.8}) {
        Polyline c;
        for (int k = 0; k <= 12; ++k) {
          const double t = k / 12.0;
          c.push_back(Vec2(len * t, y + bend * 4.0 * t * (1.0 - t)));
        }
        f.marking.strokes.push_back(uniformStroke(c, 0.22, 55.0, 0.45));
        f.lines.push_back(c);
      }
      f.along_deck = true;
      break;
    }
    case FalseKind::Stain: {
      // An irregular blob of 1-4 m across: radius wobbling with two harmonics.
      const double r = 0.5 * rng.uniform(1.0, std::min(4.0, std::max(1.0, len)));
      const double a2 = rng.uniform(0.05, 0.2), a3 = rng.uniform(0.05, 0.15);
      const double p2 = rng.uniform(0, 2 * M_PI), p3 = rng.uniform(0, 2 * M_PI);
      core::Polygon blob;
      for (int k = 0; k < 48; ++k) {
        const double t = 2 * M_PI * k / 48;
        blob.push_back(core::direction(t) * r * (1.0 + a2 * std::sin(2 * t + p2) + a3 * std::sin(3 * t + p3)));
      }
      f.marking.fills.push_back({blob, 70.0, 0.4});
      f.lines = {Polyline(blob.begin(), blob.end())};
      f.lines[0].push_back(blob.front());
      break;
    }
    case FalseKind::Shadow: {
      // A post's or railing's shadow: a straight soft band, a lamp head's blob at its end.
      const double width = rng.uniform(0.25, 0.6);
      const Polyline c = straight(Vec2(0, 0), Vec2(len, 0), 1);
      f.marking.strokes.push_back(uniformStroke(c, width, 60.0, 0.5));
      if (rng.bernoulli(0.5)) f.marking.strokes.push_back(uniformStroke(straight(Vec2(len - 1.0, 0), Vec2(len, 0), 1), 3 * width, 60.0, 0.5));
      f.lines = {c};
      break;
    }
    case FalseKind::PatchEdge: {
      // A rectangular patch of newer, lighter concrete; its joints are the crack-like edges.
      const double w = std::max(1.0, 0.5 * len), h = std::max(1.0, rng.uniform(0.3, 0.8) * len);
      const core::Polygon rect{Vec2(0, 0), Vec2(w, 0), Vec2(w, h), Vec2(0, h)};
      f.marking.fills.push_back({rect, 185.0, 0.5});
      Polyline edge(rect.begin(), rect.end());
      edge.push_back(rect.front());
      f.marking.strokes.push_back(uniformStroke(edge, 0.06, 60.0, 0.7));
      f.lines = {edge};
      break;
    }
    case FalseKind::WornMarking: {
      // A lane line worn to fragments: 0.15 m wide paint, pieces of 0.3-1.5 m with gaps.
      double x = 0.0;
      Polyline whole{Vec2(0, 0)};
      while (x < len) {
        const double piece = std::min(len - x, rng.uniform(0.3, 1.5));
        f.marking.strokes.push_back(uniformStroke(straight(Vec2(x, 0), Vec2(x + piece, 0), 1), 0.15, 225.0, rng.uniform(0.3, 0.7)));
        x += piece + rng.uniform(0.2, 1.0);
      }
      whole.push_back(Vec2(std::min(x, len), 0));
      f.lines = {whole};
      f.along_deck = true;
      break;
    }
  }
  return f;
}

FalseCrack placed(const FalseCrack& f, const Vec2& offset, double angle) {
  FalseCrack out = f;
  for (Polyline& l : out.lines)
    for (Vec2& p : l) p = rotate(p, angle) + offset;
  out.marking = transformed(f.marking, offset, angle);
  return out;
}

}  // namespace shm::deck
