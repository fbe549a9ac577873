#include <catch2/catch.hpp>

#include "experiment/claims.hpp"

#include <string>

using nlohmann::json;
namespace ex = shm::experiment;

namespace {

json cell(const std::string& density, int cars, const std::string& detector, const std::string& policy, double time_s,
          double reward, double recall) {
  return {{"density", density},
          {"cars", cars},
          {"cracks", 10},
          {"false_cracks", 0},
          {"incidents", 0},
          {"detector", detector},
          {"policy", policy},
          {"episodes", 4},
          {"mean_completion_time_s", time_s},
          {"mean_completion_time_s_ci95", 1.0},
          {"mean_reward", reward},
          {"mean_reward_ci95", 5.0},
          {"detection_recall", recall},
          {"completed_fraction", 0.75}};
}

const ex::Claim* byName(const std::vector<ex::Claim>& claims, const std::string& start) {
  for (const ex::Claim& c : claims)
    if (c.claim.starts_with(start)) return &c;
  return nullptr;
}

}  // namespace

TEST_CASE("detector claims: reductions, recall gains and reward ratios from the Canny/CNN pairs", "[experiment]") {
  const ex::ReportCells cells({cell("high", 0, "canny", "ppo", 100, 200, 0.9), cell("high", 0, "cnn", "ppo", 200, 400, 0.8),
                               cell("low", -1, "canny", "ppo", 100, 200, 0.7), cell("low", -1, "cnn", "ppo", 101, 220, 0.9)});
  const std::vector<ex::Claim> claims = ex::tableClaims(cells);
  const ex::Claim* time = byName(claims, "Canny up to 40 %");
  REQUIRE(time);
  // 0 cars: 1 - 100 / 200 = 50 %, intervals apart; density low: 1 %, intervals overlap.
  CHECK(time->measured == "median reduction 50.0 % over 2 settings; intervals separate in 1, the largest of those 50.0 % "
                          "(0 cars, 10 cracks, 0 false)");
  CHECK(time->verdict == "holds");
  const ex::Claim* detection = byName(claims, "CNN up to 12 %");
  REQUIRE(detection);
  CHECK(detection->measured == "largest gain +20.0 points of cracks found (density low, 10 cracks, 0 false: Canny 70 %, CNN 90 %)");
  CHECK(detection->verdict == "holds");
  const ex::Claim* reward = byName(claims, "CNN 1.8x");
  REQUIRE(reward);
  CHECK(reward->measured == "largest ratio 2.00x (0 cars, 10 cracks, 0 false)");
  CHECK(reward->verdict == "holds");
}

TEST_CASE("detector claims do not hold where the CNN is no better", "[experiment]") {
  const ex::ReportCells cells({cell("high", 0, "canny", "ppo", 100, 200, 0.9), cell("high", 0, "cnn", "ppo", 100, 150, 0.8)});
  const std::vector<ex::Claim> claims = ex::tableClaims(cells);
  CHECK(byName(claims, "Canny up to 40 %")->verdict == "does not hold");
  CHECK(byName(claims, "CNN up to 12 %")->measured.starts_with("largest gain -10.0 points"));
  CHECK(byName(claims, "CNN up to 12 %")->verdict == "does not hold");
  CHECK(byName(claims, "CNN 1.8x")->verdict == "does not hold");
}

TEST_CASE("policy claims: PPO against random and the lawnmower, truncated episodes counted", "[experiment]") {
  const ex::ReportCells cells({cell("none", -1, "canny", "ppo", 190, 300, 1), cell("none", -1, "canny", "random", 2000, 100, 1),
                               cell("none", -1, "canny", "lawnmower", 180, 310, 1),
                               cell("high", -1, "canny", "ppo", 300, 300, 1), cell("high", -1, "canny", "random", 2000, 296, 1),
                               cell("high", -1, "canny", "lawnmower", 200, 310, 1)});
  const std::vector<ex::Claim> claims = ex::tableClaims(cells);
  const ex::Claim* random = byName(claims, "PPO beats a random policy");
  REQUIRE(random);
  CHECK(random->measured == "PPO's mean reward higher in 2 of 2 settings, with separated intervals in 1 (a random cell has "
                            "few, widely spread episodes); 2 of 8 PPO episodes ran into env.max_steps");
  CHECK(random->verdict == "mostly, in the means");
  const ex::Claim* mower = byName(claims, "(this tool's target) PPO completion time");
  REQUIRE(mower);
  CHECK(mower->measured == "largest ratio 1.50x over 2 density/detector settings");
  CHECK(mower->verdict == "does not hold");
}

TEST_CASE("congestion claims: skips and revisits of the lawnmower, PPO's time against it", "[experiment]") {
  auto run = [](const std::string& density, int incidents, const std::string& policy, double time_s, double skips) {
    json j = cell(density, -1, "canny", policy, time_s, 0, 1);
    j["incidents"] = incidents, j["pauses"] = 40.0 + time_s / 10, j["skips"] = skips, j["cells_revisited"] = skips,
    j["cells_given_up"] = 0.5;
    return j;
  };
  const std::vector<ex::Claim> claims = ex::congestionClaims(ex::CongestionCells(
      {run("jam", 0, "lawnmower", 1000, 2.5), run("jam", 0, "ppo", 800, 1), run("jam", 0, "greedy", 900, 2),
       run("high", 2, "lawnmower", 350, 0.5), run("high", 2, "ppo", 310, 0), run("high", 2, "greedy", 300, 0.5),
       run("high", 0, "lawnmower", 200, 0), run("high", 0, "ppo", 202, 0), run("high", 0, "greedy", 200, 0)}));
  REQUIRE(claims.size() == 5);
  // Free flow (high+0) is the control: it is kept out of the standing-traffic figures.
  CHECK(claims[0].measured == "lawnmower: pauses 75-140 and skips 0.5-2.5 per episode over 2 settings with standing "
                              "traffic; skips in free flow: high+0 incidents 0.0");
  CHECK(claims[0].verdict == "holds");
  CHECK(claims[1].measured == "lawnmower: 3.0 cells per episode completed on a revisit, 1.0 given up (still blocked on the "
                              "revisit), summed over the settings with standing traffic");
  CHECK(claims[1].verdict == "holds");
  CHECK(claims[2].measured == "high+2 incidents 0.89x, jam+0 incidents 0.80x");
  CHECK(claims[2].verdict == "in part");
  CHECK(claims[3].claim == "(this tool's target) under standing traffic PPO is no slower than greedy");
  CHECK(claims[3].measured == "high+2 incidents 1.03x, jam+0 incidents 0.89x");
  CHECK(claims[3].verdict == "in part");
  CHECK(claims[4].measured == "high+0 incidents 1.01x");
  CHECK(claims[4].verdict == "holds");
  CHECK(ex::congestionClaims(ex::CongestionCells({})).empty());
}

TEST_CASE("claims as JSON: one object per claim with its four fields", "[experiment]") {
  const json j = ex::toJson({{"a", "b", "holds", "d"}});
  CHECK(j.dump() == R"([{"claim":"a","measured":"b","verdict":"holds","why":"d"}])");
}
