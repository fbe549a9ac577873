#include "env/rules.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using namespace shm::env;

TEST_CASE("pause rule: traffic over an unfinished cell forces a pause until delta pauses", "[env]") {
  const int delta = 200;
  const Control c = applyPauseRule(Action::Right, {true, false, 0}, delta);
  CHECK(c.action == Action::Pause);
  CHECK(c.forced);
  CHECK_FALSE(c.skip);
  CHECK(applyPauseRule(Action::Right, {true, false, 199}, delta).action == Action::Pause);
  // A requested pause under the rule is not an override.
  const Control asked = applyPauseRule(Action::Pause, {true, false, 3}, delta);
  CHECK(asked.action == Action::Pause);
  CHECK_FALSE(asked.forced);
}

TEST_CASE("mustPause: Alg. 1's condition for a pause, the only state that offers one", "[env]") {
  CHECK(mustPause({true, false, 0}, 200));
  CHECK(mustPause({true, false, 199}, 200));
  CHECK_FALSE(mustPause({true, false, 200}, 200));  // delta reached
  CHECK_FALSE(mustPause({false, false, 0}, 200));   // no traffic
  CHECK_FALSE(mustPause({true, true, 0}, 200));     // nothing left to see
}

TEST_CASE("pause rule: after delta pauses the move is a skip of the unfinished cell", "[env]") {
  const Control c = applyPauseRule(Action::Up, {true, false, 200}, 200);
  CHECK(c.action == Action::Up);
  CHECK_FALSE(c.forced);
  CHECK(c.skip);
  // Staying after delta is the policy's choice, not a skip.
  CHECK_FALSE(applyPauseRule(Action::Pause, {true, false, 250}, 200).skip);
}

TEST_CASE("pause rule: no traffic or a complete cell lets the move through", "[env]") {
  const Control free = applyPauseRule(Action::Left, {false, true, 0}, 200);
  CHECK(free.action == Action::Left);
  CHECK_FALSE(free.forced);
  CHECK_FALSE(free.skip);
  const Control done = applyPauseRule(Action::Left, {true, true, 0}, 200);
  CHECK(done.action == Action::Left);
  CHECK_FALSE(done.skip);
  // Leaving an unfinished cell without traffic (footprint smaller than the cell) is a skip too.
  CHECK(applyPauseRule(Action::Down, {false, false, 0}, 200).skip);
  // delta = 0: never pause.
  CHECK(applyPauseRule(Action::Down, {true, false, 0}, 0).action == Action::Down);
}

TEST_CASE("a move takes cell / speed - a pause one traffic step", "[env]") {
  CHECK(stepDuration(Action::Up, 100.0, 25.0, 0.5) == Approx(4.0));
  CHECK(stepDuration(Action::Right, 20.0, 25.0, 0.5) == Approx(0.8));
  CHECK(stepDuration(Action::Pause, 100.0, 25.0, 0.5) == Approx(0.5));
  CHECK(stepDuration(Action::Pause, 100.0, 25.0, 1.0) == Approx(1.0));
}

TEST_CASE("rewards follow Sec. IV-C with the paper's defaults", "[env]") {
  const config::RewardConfig r;
  CHECK(stepReward(r, {}) == Approx(-1.0));                           // r_m
  CHECK(stepReward(r, {true, false, false, 0, false}) == Approx(0.0)); // r_p replaces r_m
  CHECK(stepReward(r, {false, true, false, 0, false}) == Approx(4.0)); // r_m + r_nl
  CHECK(stepReward(r, {false, false, true, 0, false}) == Approx(-2.0));// r_m + r_v
  CHECK(stepReward(r, {true, false, false, 2, false}) == Approx(20.0));// r_p + 2 r_c
  CHECK(stepReward(r, {false, true, false, 1, true}) == Approx(-1 + 5 + 10 + 20));
}

TEST_CASE("a refused action is a forced pause rewarded as a move", "[env]") {
  const Control c = refuseAction();
  CHECK(c.action == Action::Pause);
  CHECK(c.forced);
  CHECK(c.refused);
  CHECK_FALSE(c.skip);
  const config::RewardConfig r;
  StepEvents e;
  e.paused = true;
  CHECK(stepReward(r, e) == Approx(r.pause));
  e.refused = true;
  CHECK(stepReward(r, e) == Approx(r.move));
}

TEST_CASE("rewards come from the config", "[env]") {
  config::RewardConfig r;
  r.move = -0.5;
  r.pause = -0.1;
  r.crack = 3.0;
  r.end = 100.0;
  CHECK(stepReward(r, {}) == Approx(-0.5));
  CHECK(stepReward(r, {true, false, false, 1, true}) == Approx(-0.1 + 3.0 + 100.0));
}

TEST_CASE("a first skip queues the cell - a skip on its revisit gives it up", "[env]") {
  CHECK(skipOutcome(false) == SkipOutcome::Queued);
  CHECK(skipOutcome(true) == SkipOutcome::GivenUp);
}

TEST_CASE("the survey is done when every surveyable cell is complete or given up", "[env]") {
  const std::vector<char> surveyable{1, 1, 0, 1};
  CHECK_FALSE(surveyDone(surveyable, {1, 0, 0, 1}, {0, 0, 0, 0}));
  CHECK(surveyDone(surveyable, {1, 0, 0, 1}, {0, 1, 0, 0}));
  CHECK(surveyDone(surveyable, {1, 1, 0, 1}, {0, 0, 0, 0}));  // off-deck cells do not count
  CHECK_FALSE(surveyDone(surveyable, {0, 1, 1, 1}, {0, 0, 1, 0}));
  // The share counts the same cells.
  CHECK(surveyShare(surveyable, {1, 0, 0, 1}, {0, 0, 0, 0}) == Approx(2.0 / 3.0));
  CHECK(surveyShare(surveyable, {1, 0, 0, 1}, {0, 1, 0, 0}) == 1.0);
  CHECK(surveyShare(surveyable, {0, 0, 1, 0}, {0, 0, 1, 0}) == 0.0);
  CHECK(surveyShare({0, 0}, {0, 0}, {0, 0}) == 1.0);
}

TEST_CASE("a close-up's time: zoom in and out, or fly over, down and back, in whole traffic steps", "[env]") {
  config::CloseUpConfig c;  // zoom 3 at 4 per s: 0.5 s each way, 0.5 s to settle
  CloseUpTime t = closeUpTime(c, 50.0, 25.0, 40.0, 0.5);
  CHECK(t.in_s == Approx(1.0));
  CHECK(t.out_s == Approx(0.5));
  CHECK(t.total_s() == Approx(1.5));
  CHECK(closeUpTime(c, 50.0, 25.0, 0.0, 0.5).total_s() == Approx(1.5));  // the gimbal aims: no flight
  c.zoom_rate_per_s = 3.0;  // 0.667 s each way: 1.167 s in, rounded up to 1.5 s
  t = closeUpTime(c, 50.0, 25.0, 40.0, 0.5);
  CHECK(t.in_s == Approx(1.5));
  CHECK(t.out_s == Approx(1.0));
  c.method = config::CloseUpMethod::Descend;  // 30 m at 25 m/s and 50 (1 - 1/3) m at 3 m/s each way
  t = closeUpTime(c, 50.0, 25.0, 30.0, 0.5);
  CHECK(t.in_s == Approx(13.0));   // 1.2 + 11.11 + 0.5 = 12.81 s
  CHECK(t.out_s == Approx(12.5));  // 12.31 s
  CHECK(closeUpTime(c, 50.0, 25.0, 30.0, 0.1).total_s() == Approx(12.9 + 12.4));
}
