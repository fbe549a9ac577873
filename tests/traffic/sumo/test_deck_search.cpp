#include "traffic/sumo/deck_search.hpp"

#include "traffic/bridge_geometry.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace shm;
using namespace shm::traffic::sumo;

TEST_CASE("candidate lanes: those through the grown deck, with the span of positions inside it", "[traffic]") {
  // A 100 m x 3.2 m deck along x from 0.
  const auto deck = traffic::bridgeGeometry({core::LaneShape{"e_0", "e", {{0, 0}, {100, 0}}, 3.2}}, 0.0);
  const auto lane = [&](std::string id, core::Vec2 a, core::Vec2 b) {
    LaneGeom g;
    g.id = std::move(id);
    g.deck = {deck.frame.toLocal(a), deck.frame.toLocal(b)};
    g.length_m = (b - a).norm();
    g.half_width_m = 1.6;
    return g;
  };
  const auto found = candidateLanes({lane("long", {-500, 0}, {500, 0}), lane("far", {-500, 200}, {500, 200}),
                                     lane("on", {10, 0}, {20, 0})},
                                    deck, 30.0);
  REQUIRE(found.size() == 2);
  CHECK(found[0].lane == "long");
  CHECK_FALSE(found[0].whole);
  // Deck x from -31.6 to 131.6 (reach + half width), lane positions from 500 m before x = 0.
  CHECK(found[0].from_m == Approx(500 - 31.6 - 1.0).margin(0.2));
  CHECK(found[0].to_m == Approx(500 + 131.6 + 1.0).margin(0.2));
  CHECK(found[1].lane == "on");
  CHECK(found[1].whole);
  CHECK(contextRadius(deck, 30.0) == Approx(std::hypot(50 + 35.0, deck.breadth / 2 + 35.0)));
}
