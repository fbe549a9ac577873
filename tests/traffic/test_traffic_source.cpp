#include "traffic/traffic_source.hpp"

#include "core/error.hpp"

#include <catch2/catch.hpp>

using namespace shm;

TEST_CASE("stepsFor rounds to whole steps and takes at least one", "[traffic]") {
  CHECK(traffic::stepsFor(4.0, 0.5) == 8);
  CHECK(traffic::stepsFor(0.7, 0.5) == 1);
  CHECK(traffic::stepsFor(0.8, 0.5) == 2);
  CHECK(traffic::stepsFor(0.0, 0.5) == 1);
}

TEST_CASE("NoTraffic advances time in steps and never has vehicles", "[traffic]") {
  traffic::NoTraffic none(0.5);
  CHECK(none.time() == 0.0);
  none.advance(3.0);
  none.advance(0.1);
  CHECK(none.time() == Approx(3.5));
  CHECK(none.footprints().empty());
  CHECK(none.stepLength() == 0.5);
}
