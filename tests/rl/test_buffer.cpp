#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "rl/buffer.hpp"

using namespace shm::rl;

TEST_CASE("the rollout buffer stores transitions column-wise and computes GAE on finish", "[rl]") {
  RolloutBuffer buf(3, 2, 3);
  Observation o(2);
  o << 1.0f, 2.0f;
  buf.add(o, {true, false, true}, 2, -0.5f, 1.0f, 1.0f, false, 7.0f);
  o << 3.0f, 4.0f;
  buf.add(o, {true, true, true}, 1, -1.0f, 1.0f, 1.0f, true, 0.0f);
  CHECK_FALSE(buf.full());
  o << 5.0f, 6.0f;
  buf.add(o, {false, true, false}, 1, -0.1f, 2.0f, 0.0f, true, 3.0f);
  REQUIRE(buf.full());
  CHECK(buf.observations()(1, 2) == 6.0f);
  CHECK(buf.masks()(1, 0) == false);
  CHECK(buf.masks()(2, 0) == true);
  CHECK(buf.actions()[0] == 2);
  CHECK(buf.logProbs()[1] == -1.0f);
  buf.finish(100.0f, 0.5, 1.0);
  REQUIRE(buf.finished());
  // Step 0's end value 7 is dropped because the episode did not end there.
  CHECK(buf.advantages()[2] == Approx(0 + 0.5 * 3 - 2));
  CHECK(buf.advantages()[1] == Approx(1 - 1));
  CHECK(buf.advantages()[0] == Approx(1 + 0.5 * 1 - 1 + 0.5 * buf.advantages()[1]));
  CHECK(buf.returns()[2] == Approx(1.5));
  buf.clear();
  CHECK(buf.size() == 0);
  CHECK_FALSE(buf.finished());
}

TEST_CASE("the rollout buffer rejects overflow, bad sizes and masked actions", "[rl]") {
  RolloutBuffer buf(1, 2, 2);
  const Observation o = Observation::Zero(2);
  CHECK_THROWS_AS(buf.add(Observation::Zero(3), {true, true}, 0, 0, 0, 0, false, 0), shm::core::Error);
  CHECK_THROWS_AS(buf.add(o, {true}, 0, 0, 0, 0, false, 0), shm::core::Error);
  CHECK_THROWS_AS(buf.add(o, {false, true}, 0, 0, 0, 0, false, 0), shm::core::Error);
  CHECK_THROWS_WITH(buf.add(o, {true, false}, 0, 0, 0, 0, false, 0, 1), Catch::Contains("teacher action 1 is not valid"));
  CHECK_THROWS_AS(buf.add(o, {true, true}, 0, 0, 0, 0, false, 0, 2), shm::core::Error);
  CHECK_THROWS_AS(buf.finish(0, 0.9, 0.9), shm::core::Error);
  buf.add(o, {true, true}, 1, 0, 0, 0, false, 0, 0);
  CHECK(buf.teacherActions()[0] == 0);
  CHECK_THROWS_AS(buf.add(o, {true, true}, 1, 0, 0, 0, false, 0), shm::core::Error);
  CHECK_THROWS_AS(RolloutBuffer(0, 2, 2), shm::core::Error);
}
