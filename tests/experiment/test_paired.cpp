#include "experiment/paired.hpp"

#include "core/error.hpp"

#include <catch2/catch.hpp>

using namespace shm::experiment;

TEST_CASE("the interquartile mean drops a quarter of the values at each end", "[experiment]") {
  CHECK(interquartileMean({8, 1, 7, 2, 6, 3, 5, 4}) == Approx(4.5));  // mean of 3, 4, 5, 6
  CHECK(interquartileMean({1, 2, 3, 100}) == Approx(2.5));           // the outlier is gone
  CHECK(interquartileMean({1, 2, 30}) == Approx(11.0));               // under four values: nothing dropped
  CHECK(interquartileMean({5, 1, 2, 3, 4}) == Approx(3.0));           // floor(5 / 4) = 1 from each end
  CHECK(interquartileMean({}) == 0.0);
}

TEST_CASE("quantiles interpolate between order statistics", "[experiment]") {
  CHECK(quantile({3, 1, 2, 4}, 0.0) == 1.0);
  CHECK(quantile({3, 1, 2, 4}, 1.0) == 4.0);
  CHECK(quantile({3, 1, 2, 4}, 0.5) == Approx(2.5));
  CHECK(quantile({10, 20}, 0.25) == Approx(12.5));
  CHECK_THROWS_AS(quantile({}, 0.5), shm::core::Error);
}

TEST_CASE("the bootstrap interval of the mean: exact for a constant, the extremes for two values", "[experiment]") {
  const Interval c = bootstrapMeanInterval({0.8, 0.8, 0.8}, 2000, 1);
  CHECK(c.low == Approx(0.8));
  CHECK(c.high == Approx(0.8));
  // Means of two draws from {1, 3}: 1, 2 or 3 with probability 1/4, 1/2, 1/4, so the 2.5 % and
  // 97.5 % quantiles of 10,000 resamples are 1 and 3.
  const Interval two = bootstrapMeanInterval({1, 3}, 10000, 7);
  CHECK(two.low == Approx(1.0));
  CHECK(two.high == Approx(3.0));
  // Seeded: the same seed gives the same interval; it holds the mean and narrows with more episodes.
  std::vector<double> xs;
  for (int i = 0; i < 40; ++i) xs.push_back(0.5 + 0.025 * i);  // mean 0.9875
  const Interval a = bootstrapMeanInterval(xs, 5000, 3), b = bootstrapMeanInterval(xs, 5000, 3);
  CHECK(a.low == b.low);
  CHECK(a.high == b.high);
  CHECK(a.low < 0.9875);
  CHECK(a.high > 0.9875);
  CHECK(a.high - a.low < 0.25);
  CHECK(bootstrapMeanInterval({}, 100, 1).high == 0.0);
}

TEST_CASE("paired ratios: mean, interval, IQM and share faster over the same episodes", "[experiment]") {
  const Paired p = pairedRatios({50, 90, 100, 240}, {100, 100, 100, 200});
  CHECK(p.episodes == 4);
  REQUIRE(p.ratios.size() == 4);
  CHECK(p.ratios[0] == Approx(0.5));
  CHECK(p.ratios[3] == Approx(1.2));
  CHECK(p.mean_ratio == Approx((0.5 + 0.9 + 1.0 + 1.2) / 4));
  CHECK(p.iqm_ratio == Approx(0.95));    // mean of 0.9 and 1.0
  CHECK(p.share_faster == Approx(0.5));  // 0.5 and 0.9; 1.0 is a tie, not faster
  CHECK(p.ci95.low >= 0.5);
  CHECK(p.ci95.high <= 1.2);
  CHECK(p.ci95.low < p.mean_ratio);
  CHECK(p.ci95.high > p.mean_ratio);
  const nlohmann::json j = pairedJson(p, "lawnmower");
  CHECK(j["reference"] == "lawnmower");
  CHECK(j["faster_holds"] == false);
  CHECK(j["slower_holds"] == false);
  // Every episode faster: the claim holds.
  const nlohmann::json fast = pairedJson(pairedRatios({80, 70, 90}, {100, 100, 100}), "lawnmower");
  CHECK(fast["faster_holds"] == true);
  CHECK(fast["share_faster"] == Approx(1.0));
  CHECK_THROWS_AS(pairedRatios({1, 2}, {1}), shm::core::Error);
  CHECK_THROWS_AS(pairedRatios({1}, {0}), shm::core::Error);
}
