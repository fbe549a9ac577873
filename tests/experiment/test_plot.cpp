#include <catch2/catch.hpp>

#include "experiment/inspection_run.hpp"
#include "experiment/plot.hpp"

#include <filesystem>

using namespace shm;

namespace {
/// Rows of column `x` painted in the bar colour.
int barPixels(const deck::Image& img, int x) {
  int n = 0;
  for (int r = 0; r < img.height; ++r)
    n += img.at(r, x, 0) == 70 && img.at(r, x, 1) == 130 && img.at(r, x, 2) == 180;
  return n;
}

/// Columns holding bar-coloured pixels, left to right, grouped into bars (a whisker's one-pixel
/// line splits a bar, so gaps under 3 columns join): each bar's middle column.
std::vector<int> barCentres(const deck::Image& img) {
  std::vector<int> centres;
  int start = -1, last = -10;
  for (int x = 0; x < img.width; ++x) {
    if (barPixels(img, x) == 0) continue;
    if (x - last >= 3) {
      if (start >= 0) centres.push_back((start + last) / 2);
      start = x;
    }
    last = x;
  }
  if (start >= 0) centres.push_back((start + last) / 2);
  return centres;
}
}  // namespace

TEST_CASE("bar heights follow the values, negative bars hang below zero", "[experiment]") {
  const deck::Image img = experiment::barChart("t", "s", {{"a", 1.0, 0.0}, {"b", 2.0, 0.0}, {"c", 4.0, 0.5}});
  CHECK(img.channels == 3);
  const auto c = barCentres(img);
  REQUIRE(c.size() == 3);
  const int h1 = barPixels(img, c[0] - 2), h2 = barPixels(img, c[1] - 2), h4 = barPixels(img, c[2] - 2);
  CHECK(h2 == Approx(2.0 * h1).margin(2));
  CHECK(h4 == Approx(4.0 * h1).margin(3));

  const deck::Image neg = experiment::barChart("t", "s", {{"up", 1.0, 0.0}, {"down", -1.0, 0.0}});
  const auto n = barCentres(neg);
  REQUIRE(n.size() == 2);
  auto topRow = [&](int x) {
    for (int r = 0; r < neg.height; ++r)
      if (neg.at(r, x, 0) == 70 && neg.at(r, x, 1) == 130 && neg.at(r, x, 2) == 180) return r;
    return -1;
  };
  CHECK(barPixels(neg, n[0] - 2) == Approx(barPixels(neg, n[1] - 2)).margin(2));
  CHECK(topRow(n[1] - 2) > topRow(n[0] - 2));  // the negative bar starts where the positive one ends
}

TEST_CASE("a cell's label names traffic, cracks, detector and policy", "[experiment]") {
  experiment::CellResult cell;
  cell.spec.settings.traffic.density = config::Density::High;
  cell.spec.settings.cracks.count = 10;
  cell.spec.settings.cracks.false_count = 2;
  cell.spec.policy = experiment::PolicyKind::Ppo;
  CHECK(experiment::cellLabel(experiment::summaryJson(cell)) == "high c10 f2 canny ppo");
  cell.spec.settings.traffic.fixed_count = 2;
  CHECK(experiment::cellLabel(experiment::summaryJson(cell)) == "2 cars c10 f2 canny ppo");
}

TEST_CASE("a sweep's plots land in --out/plots on commit", "[experiment]") {
  const auto out = std::filesystem::temp_directory_path() / "shm_test_plots";
  std::filesystem::remove_all(out);
  experiment::CellResult cell;
  for (double r : {10.0, 30.0}) {
    env::EpisodeResult e;
    e.metrics.total_reward = r;
    e.metrics.completion_time_s = 100 + r;
    e.metrics.cracks_total = 5;
    e.metrics.cracks_detected = 4;
    cell.episodes.push_back(e);
  }
  {
    core::OutputDir dir(out, "test");
    const nlohmann::json run = experiment::summaryJson(cell);
    experiment::writePlots(dir, nlohmann::json::array({run, run}));
    CHECK_FALSE(std::filesystem::exists(out / "plots"));
    dir.commit();
  }
  for (const char* f : {"reward.png", "completion_time.png", "cracks_detected.png"}) {
    const deck::Image img = deck::readImage((out / "plots" / f).string(), 3);
    CHECK(barCentres(img).size() == 2);
  }
  std::filesystem::remove_all(out);
}
