#include "traffic/continuing.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using namespace shm::traffic;

TEST_CASE("continuing traffic restarts the clock per episode but advances the shared source", "[traffic]") {
  NoTraffic shared(0.5);
  shared.advance(10.0);
  const TrafficFactory make = continuingFactory(shared);
  auto first = make(1);
  CHECK(first->time() == 0.0);
  first->advance(4.0);
  CHECK(first->time() == Approx(4.0));
  CHECK(shared.time() == Approx(14.0));
  first.reset();
  auto second = make(2);
  CHECK(second->time() == 0.0);
  second->advance(0.5);
  CHECK(shared.time() == Approx(14.5));
  CHECK(second->stepLength() == 0.5);
  CHECK(second->footprints().empty());
}
