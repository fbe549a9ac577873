#include <catch2/catch.hpp>

#include "experiment/sweep.hpp"

using namespace shm::experiment;

TEST_CASE("axes expand to every combination, first axis slowest", "[experiment]") {
  auto cells = expand({{"traffic.density", "--density", {"low", "high"}}, {"traffic.fixed_count", "--cars", {"0", "2", "5"}}});
  REQUIRE(cells.size() == 6);
  CHECK(cells[0][0].value == "low");
  CHECK(cells[0][1].value == "0");
  CHECK(cells[2][1].value == "5");
  CHECK(cells[3][0].value == "high");
  CHECK(cells[5][1].flag == "--cars");
  CHECK(expand({}).size() == 1);
}

TEST_CASE("comma lists are split and trimmed", "[experiment]") {
  CHECK(splitList("none, low,,high ") == std::vector<std::string>{"none", "low", "high"});
  CHECK(splitList("").empty());
}
