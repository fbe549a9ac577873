#include <catch2/catch.hpp>

#include "deck/crack.hpp"

#include <set>

using namespace shm;
using namespace shm::deck;

namespace {

double maxWidth(const Crack& c) {
  double w = 0.0;
  for (const Stroke& s : c.marking.strokes)
    for (double x : s.widths) w = std::max(w, x);
  return w;
}

}  // namespace

TEST_CASE("every crack kind stays within the length and width limits", "[deck]") {
  const config::CrackConfig cfg;  // 2-20 m, 0.1-1 m
  core::Rng rng(7);
  for (CrackKind k : {CrackKind::Straight, CrackKind::Forked, CrackKind::Parabolic, CrackKind::SShaped, CrackKind::FreeCurve})
    for (int i = 0; i < 40; ++i) {
      const Crack c = makeCrack(k, cfg, rng);
      INFO(toString(k) << " #" << i);
      CHECK(c.kind == k);
      CHECK(c.length_m >= cfg.min_length_m * 0.99);
      CHECK(c.length_m <= cfg.max_length_m * 1.0001);
      CHECK(c.width_m >= cfg.min_width_m);
      CHECK(c.width_m <= cfg.max_width_m);
      CHECK(maxWidth(c) <= c.width_m + 1e-12);
      // Jags stay close to the ground-truth spine.
      for (const Stroke& s : c.marking.strokes)
        for (const core::Vec2& p : s.centre) CHECK(distanceTo(c, p) <= 0.25 * c.width_m + 0.05 + 1e-9);
    }
}

TEST_CASE("forked cracks branch at an angle within the configured range", "[deck]") {
  const config::CrackConfig cfg;
  core::Rng rng(11);
  for (int i = 0; i < 50; ++i) {
    const Crack c = makeCrack(CrackKind::Forked, cfg, rng);
    REQUIRE(c.spine.size() == 2);
    const core::Vec2 stem = c.spine[0].back() - c.spine[0].front();
    const core::Vec2 branch = c.spine[1].back() - c.spine[1].front();
    const double angle = std::acos(stem.normalized().dot(branch.normalized())) * 180.0 / M_PI;
    CHECK(angle >= cfg.fork_min_deg - 1e-9);
    CHECK(angle <= cfg.fork_max_deg + 1e-9);
    CHECK(c.fork_angle_rad * 180.0 / M_PI == Approx(angle));
    // The branch leaves from a point on the stem.
    CHECK(distanceTo(c.spine[0], c.spine[1].front()) < 1e-9);
    CHECK(c.length_m == Approx(core::length(c.spine[0]) + core::length(c.spine[1])));
  }
}

TEST_CASE("curved cracks run from the Bezier's first to its last control point", "[deck]") {
  const config::CrackConfig cfg;
  core::Rng rng(3);
  for (CrackKind k : {CrackKind::Parabolic, CrackKind::SShaped, CrackKind::FreeCurve}) {
    const Crack local = makeCrack(k, cfg, rng);
    const Crack c = placed(local, core::Vec2(40, 30), 1.2);
    REQUIRE(c.spine.size() == 1);
    CHECK((c.spine[0].front() - c.bezier[0]).norm() < 1e-9);
    CHECK((c.spine[0].back() - c.bezier[3]).norm() < 1e-9);
    CHECK((bezierPoint(c.bezier, 0.0) - c.bezier[0]).norm() < 1e-12);
    CHECK((bezierPoint(c.bezier, 1.0) - c.bezier[3]).norm() < 1e-9);
    CHECK(core::length(c.spine[0]) == Approx(local.length_m));
  }
  // Parabolic: both inner control points on one side of the chord; S-shaped: one either side.
  const Crack p = makeCrack(CrackKind::Parabolic, cfg, rng);
  CHECK(p.bezier[1].y() * p.bezier[2].y() > 0);
  const Crack s = makeCrack(CrackKind::SShaped, cfg, rng);
  CHECK(s.bezier[1].y() * s.bezier[2].y() < 0);
}

TEST_CASE("crack kinds are drawn at random, all of them", "[deck]") {
  core::Rng rng(5);
  std::set<CrackKind> seen;
  int straight = 0;
  for (int i = 0; i < 600; ++i) {
    const CrackKind k = drawCrackKind(rng);
    seen.insert(k);
    straight += k == CrackKind::Straight;
  }
  CHECK(seen.size() == 5);
  CHECK(straight > 150);  // about a third
  CHECK(straight < 250);
}
