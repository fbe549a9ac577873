#include "core/error.hpp"
#include "env/action.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using namespace shm::env;

TEST_CASE("moves change one grid coordinate - up is +row and right is +col", "[env]") {
  const deck::Cell c{3, 2};
  CHECK(target(c, Action::Up) == deck::Cell{3, 3});
  CHECK(target(c, Action::Down) == deck::Cell{3, 1});
  CHECK(target(c, Action::Left) == deck::Cell{2, 2});
  CHECK(target(c, Action::Right) == deck::Cell{4, 2});
  CHECK(target(c, Action::Pause) == c);
}

TEST_CASE("moveBetween inverts target and gives pause for non-neighbours", "[env]") {
  const deck::Cell c{1, 1};
  for (Action a : kMoves) CHECK(moveBetween(c, target(c, a)) == a);
  CHECK(moveBetween(c, c) == Action::Pause);
  CHECK(moveBetween(c, {3, 1}) == Action::Pause);
  CHECK(moveBetween(c, {2, 2}) == Action::Pause);
}

TEST_CASE("action indices outside the five actions are refused", "[env]") {
  CHECK(actionOf(4) == Action::Pause);
  CHECK(std::string(toString(actionOf(0))) == "up");
  CHECK_THROWS_AS(actionOf(5), core::Error);
  CHECK_THROWS_AS(actionOf(-1), core::Error);
}
