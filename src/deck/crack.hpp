#pragma once
// Real cracks as the paper draws them (Sec. III-A): a straight line; a fork (a line crack
// extended at a random angle and length); a curve from a cubic Bezier (parabolic, S-shaped or
// free). Geometry is made in a local frame starting at the origin; ground_truth places it.

#include "config/deck.hpp"
#include "core/geometry.hpp"
#include "core/rng.hpp"
#include "deck/paint.hpp"

#include <array>
#include <string>
#include <vector>

namespace shm::deck {

inline constexpr double kCrackTone = 28.0;  ///< grey of an open crack's shadowed inside, 0-255
inline constexpr double kCrackAlpha = 0.9;  ///< opacity of a crack at least one pixel wide

enum class CrackKind { Straight, Forked, Parabolic, SShaped, FreeCurve };

/// "straight", "forked", "parabolic", "s_shaped", "free_curve".
std::string toString(CrackKind kind);

struct Crack {
  CrackKind kind = CrackKind::Straight;
  std::vector<core::Polyline> spine;  ///< ground-truth centre lines, m; [0] the main line, [1] a fork's branch
  Marking marking;                    ///< jagged, tapered outline as painted
  double length_m = 0.0;              ///< total spine length (main line + branch), m
  double width_m = 0.0;               ///< widest point, m (the taper and jags only narrow it)
  double fork_angle_rad = 0.0;        ///< forked: angle between branch and stem, rad; else 0
  std::array<core::Vec2, 4> bezier{}; ///< curved kinds: control points P0..P3, m; else unused
};

/// Kinds drawn at random as the paper does: straight, forked and curved equally likely, the
/// curved third split evenly over parabolic, S-shaped and free curves.
CrackKind drawCrackKind(core::Rng& rng);

/// A crack of `kind` in a local frame (main line from the origin along +x), with length in
/// [min_length_m, max_length_m] and width in [min_width_m, max_width_m] from `cfg`.
Crack makeCrack(CrackKind kind, const config::CrackConfig& cfg, core::Rng& rng);

/// Point of the cubic Bezier with control points `p` at parameter t in [0, 1].
core::Vec2 bezierPoint(const std::array<core::Vec2, 4>& p, double t);

/// The crack rotated by `angle` about the local origin, then moved by `offset`.
Crack placed(const Crack& crack, const core::Vec2& offset, double angle);

/// Smallest distance from `p` to the crack's spine, m (for matching detections to the truth).
double distanceTo(const Crack& crack, const core::Vec2& p);

}  // namespace shm::deck
