#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "experiment/report.hpp"

#include <string>
#include <vector>

using nlohmann::json;
namespace ex = shm::experiment;

namespace {

/// A summary.json cell as shm_cosim writes it, with the figures the tables read.
json cell(const std::string& density, int cars, int false_cracks, const std::string& detector, const std::string& policy,
          double time_s, double time_ci95 = 0.0) {
  return {{"density", density},       {"cars", cars},
          {"cracks", 10},             {"false_cracks", false_cracks},
          {"incidents", 0},           {"detector", detector},
          {"policy", policy},         {"episodes", 5},
          {"mean_reward", 300.0},     {"mean_reward_ci95", 4.0},
          {"mean_completion_time_s", time_s}, {"mean_completion_time_s_ci95", time_ci95},
          {"cracks_detected", 9.2},   {"cracks_total", 10.0},
          {"false_detections", 1.4},  {"false_detections_ci95", 0.5},
          {"pauses", 3.0},            {"pauses_ci95", 1.0},
          {"skips", 0.0},             {"skips_ci95", 0.0},
          {"coverage", 0.9994},       {"mean_vehicles_on_deck", 12.4},
          {"completed_fraction", 0.8}, {"detection_recall", 0.92},
          {"detection_recall_ci95", 0.04},
          {"miss_reasons", {{"scored_under_threshold", 0.6}, {"at_frame_border_only", 0.2}}}};
}

}  // namespace

TEST_CASE("report cells: a fixed count is keyed as cars, a setting given twice is an error", "[experiment]") {
  const ex::ReportCells cells({cell("high", 2, 0, "canny", "ppo", 200), cell("low", -1, 0, "canny", "ppo", 190)});
  CHECK(cells.find({"cars", 2, 10, 0, "canny", "ppo"}) != nullptr);
  CHECK(cells.find({"high", 2, 10, 0, "canny", "ppo"}) == nullptr);
  CHECK(cells.find({"low", -1, 10, 0, "canny", "ppo"}) != nullptr);
  CHECK_THROWS_WITH(ex::ReportCells({cell("low", -1, 0, "cnn", "ppo", 1), cell("low", -1, 0, "cnn", "ppo", 2)}),
                    Catch::Contains("two cells with the setting density low, cars -1, cracks 10, false cracks 0, "
                                    "detector cnn, policy ppo"));
}

TEST_CASE("scheme table: completion time relative to the reference cell, missing cells left out", "[experiment]") {
  const ex::ReportCells cells({cell("high", 0, 0, "canny", "ppo", 200, 10), cell("high", 2, 5, "canny", "ppo", 250, 5),
                               cell("high", 2, 5, "cnn", "ppo", 999)});
  const std::string t = ex::schemeTable(cells, "canny", "cars", "Table IV: Canny");
  CHECK(t.starts_with("**Table IV: Canny**\n\n| false cracks | cars | episodes |"));
  CHECK(t.find("| 0 | 0 | 5 | 300.0 ± 4.0 | 100.0 ± 5.0 | 200.0 ± 10.0 | 9.2 / 10 | 1.4 ± 0.5 | 3.0 ± 1.0 | 0.0 ± 0.0 |\n") !=
        std::string::npos);
  CHECK(t.find("| 5 | 2 | 5 | 300.0 ± 4.0 | 125.0 ± 2.5 | 250.0 ± 5.0 |") != std::string::npos);
  CHECK(t.find("| 1 |") == std::string::npos);  // no cell with 1 false crack
  CHECK(t.find("999") == std::string::npos);    // the CNN's cell is in Table V
  CHECK(t.ends_with("Reference (100 %): false cracks 0, cars 0, 200.0 s. Intervals are 95 % Student t over episodes; "
                    "the relative time's interval treats the reference as exact.\n"));
  // Without its reference the relative column has no figure.
  const std::string d = ex::schemeTable(cells, "cnn", "cars", "Table V");
  CHECK(d.find("| 5 | 2 | 5 | 300.0 ± 4.0 | - | 999.0 ± 0.0 |") != std::string::npos);
}

TEST_CASE("policies table: one row per density, detector and policy present", "[experiment]") {
  const ex::ReportCells cells({cell("none", -1, 0, "canny", "lawnmower", 180), cell("none", -1, 0, "canny", "ppo", 181),
                               cell("high", -1, 0, "cnn", "random", 1900)});
  const std::string t = ex::policiesTable(cells);
  const size_t ppo = t.find("| none | canny | ppo | 5 |"), mower = t.find("| none | canny | lawnmower | 5 |"),
               rnd = t.find("| high | cnn | random | 5 | 300.0 ± 4.0 | 1900.0 ± 0.0 | 9.2 / 10 | 1.4 ± 0.5 | 0.999 | 3.0 ± 1.0 "
                            "| 0.0 ± 0.0 | 12 |");
  CHECK(ppo < mower);
  CHECK(mower < rnd);
  CHECK(rnd != std::string::npos);
}

TEST_CASE("congestion table: jam after the free-flow levels, time against the lawnmower's", "[experiment]") {
  json jam = cell("jam", -1, 0, "canny", "lawnmower", 1000), jamPpo = cell("jam", -1, 0, "canny", "ppo", 810);
  json high = cell("high", -1, 0, "canny", "greedy", 300);
  high["incidents"] = 2;
  for (json* j : {&jam, &jamPpo, &high})
    (*j)["revisits"] = 1.5, (*j)["cells_revisited"] = 1.0, (*j)["cells_given_up"] = 0.25;
  const std::string t = ex::congestionTable(ex::CongestionCells({jamPpo, jam, high}));
  const size_t h = t.find("| high | 2 | greedy | 5 | 300.0 ± 0.0 | - |"), m = t.find("| jam | 0 | lawnmower | 5 | 1000.0 ± 0.0 | 1.00 |"),
               p = t.find("| jam | 0 | ppo | 5 | 810.0 ± 0.0 | 0.81 | 3.0 | 0.0 | 1.5 | 1.0 | 0.2 | 9.2 / 10 | 0.20 |");
  CHECK(h < m);
  CHECK(m < p);
  CHECK(p != std::string::npos);
  CHECK(ex::congestionTable(ex::CongestionCells({})).empty());
}

TEST_CASE("headline tables: every policy and detector at the densest live traffic, congestion by policy", "[experiment]") {
  std::vector<json> runs = {cell("low", -1, 0, "canny", "ppo", 190), cell("high", -1, 0, "cnn", "ppo", 201),
                            cell("high", -1, 0, "canny", "lawnmower", 205), cell("high", -1, 1, "canny", "ppo", 400),
                            cell("cars", 2, 0, "canny", "ppo", 188)};
  for (json& r : runs) r["net"] = "/nets/bridge.net.xml", r["seed"] = 1001;
  runs[2]["mean_vehicles_on_deck"] = 30.2;
  json jam = cell("jam", -1, 0, "canny", "lawnmower", 1000), jamPpo = cell("jam", -1, 0, "canny", "ppo", 810);
  jamPpo["incidents"] = 2;
  const std::string t = ex::headlineTables(runs, ex::ReportCells(runs), ex::CongestionCells({jamPpo, jam}));
  CHECK(t.starts_with("Surveys of `bridge.net.xml` at high traffic density (12-30 vehicles on the deck), 10 real cracks, "
                      "no false cracks, master seed 1001;"));
  const size_t lawnmower = t.find("| canny | lawnmower | 5 | 205.0 ± 0.0 | 300.0 ± 4.0 | 9.2 / 10 | 1.4 ± 0.5 | 3.0 ± 1.0 | 0.0 ± 0.0 |"),
               cnn = t.find("| cnn | ppo | 5 | 201.0"), congestion = t.find("| density | incidents | lawnmower | ppo |\n|---|---|---|---|");
  CHECK(lawnmower < cnn);
  CHECK(cnn < congestion);
  CHECK(congestion != std::string::npos);
  CHECK(t.find("400.0") == std::string::npos);  // a false crack cell
  CHECK(t.find("190.0") == std::string::npos);  // a lighter density
  CHECK(t.find("| jam | 0 | 1000.0 ± 0.0 | - |\n| jam | 2 | - | 810.0 ± 0.0 |") != std::string::npos);
  CHECK(ex::liveDensities(runs) == std::vector<std::string>{"low", "high"});
  const std::vector<json> fixedOnly = {runs.back()};
  CHECK(ex::headlineTables(fixedOnly, ex::ReportCells(fixedOnly), ex::CongestionCells({})).empty());
}

TEST_CASE("miss reasons table: the fixed-count PPO cells, one column per reason", "[experiment]") {
  const ex::ReportCells cells({cell("high", 2, 0, "cnn", "ppo", 1), cell("high", 0, 5, "canny", "ppo", 1),
                               cell("high", 0, 0, "canny", "random", 1), cell("low", -1, 0, "canny", "ppo", 1)});
  const std::string t = ex::missReasonsTable(cells);
  CHECK(t.starts_with("| detector | cars | false cracks | found / real | recall | at frame border only | scored under "
                      "threshold |\n|---|---|---|---|---|---|---|\n| canny | 0 | 5 | 9.2 / 10 | 0.92 ± 0.04 | 0.2 | 0.6 |\n"
                      "| cnn | 2 | 0 |"));
  CHECK(std::count(t.begin(), t.end(), '\n') == 4);
  CHECK(ex::missReasonsTable(ex::ReportCells({})).empty());
}

TEST_CASE("detectors table: accuracy from shm_detect, timing and frame figures from shm_bench", "[experiment]") {
  const std::string t = ex::detectorsTable(
      {{{"detector", "cnn"}, {"accuracy", 0.9876}, {"precision", 1.0}, {"recall", 0.5}, {"f1", 0.66}, {"images", 1000}}},
      {{{"name", "cnn_frame_ms"}, {"value", 7.125}}, {{"name", "cnn_frame_crack_recall"}, {"value", 0.95}}});
  CHECK(t.find("| cnn | 7.12 | 60 | 0.988 | 1.000 | 0.500 | 0.660 | 0.996 | 1000 | 0.950 | nan |") != std::string::npos);
  CHECK(t.find("| canny | nan | 22 | nan |") != std::string::npos);
}

TEST_CASE("tables.md row: a live-traffic cell has no car count", "[experiment]") {
  const std::string row = ex::tablesMarkdownRow(cell("none", -1, 0, "canny", "lawnmower", 180.25, 1.5));
  CHECK(row == "| none | - | 0 | canny | lawnmower | 5 | 300.00 ± 4.00 | 180.2 ± 1.5 | 9.2 / 10.0 | 1.4 | 0.999 | 3.0 | 0.0 "
               "| 12.4 |\n");
  CHECK(ex::tablesMarkdownHeader().find("| density | cars |") == 0);
}

TEST_CASE("tables.md paired row: ratios with their intervals and the verdict; none without paired figures", "[experiment]") {
  json run = cell("jam", -1, 0, "canny", "ppo", 600.0, 50.0);
  CHECK(ex::pairedMarkdownRow(run).empty());
  run["incidents"] = 2;
  run["paired"] = {{"reference", "lawnmower"}, {"mean_ratio", 0.8}, {"ci95_low", 0.7}, {"ci95_high", 0.9},
                   {"iqm_ratio", 0.79}, {"share_faster", 0.9}, {"faster_holds", true}, {"slower_holds", false}};
  run["over_oracle"] = {{"mean_ratio", 1.5}, {"ci95_low", 1.25}, {"ci95_high", 1.75}};
  CHECK(ex::pairedMarkdownRow(run) == "| jam | 2 | - | 0 | canny | ppo | 5 | lawnmower | 0.800 [0.700, 0.900] | 0.790 | 0.90 | "
                                      "faster | 1.500 [1.250, 1.750] | - |\n");
  CHECK(ex::pairedMarkdownHeader().find("| density | incidents | cars |") == 0);
}
