#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "experiment/inspection_run.hpp"
#include "experiment/results_report.hpp"

#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;
namespace ex = shm::experiment;

namespace {

fs::path freshDir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("shm_test_report_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string read(const fs::path& p) {
  std::ifstream f(p);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

/// A summary.json cell as shm_cosim writes it: two episodes of a lawnmower survey.
nlohmann::json cellRun() {
  ex::CellResult cell;
  cell.spec.policy = ex::PolicyKind::Lawnmower;
  for (double t : {100.0, 120.0}) {
    shm::env::EpisodeResult e;
    e.metrics.completion_time_s = t;
    cell.episodes.push_back(e);
  }
  return ex::summaryJson(cell);
}

}  // namespace

TEST_CASE("a summary with a figure or setting missing or mistyped fails, naming the cell and the key", "[experiment]") {
  const fs::path dir = freshDir("schema");
  auto failure = [&](nlohmann::json second) {
    write(dir / "summary.json", nlohmann::json{{"runs", {cellRun(), second}}}.dump());
    try {
      ex::readSummaryRuns(dir);
    } catch (const shm::core::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  nlohmann::json run = cellRun();
  run.erase("mean_completion_time_s");
  CHECK_THAT(failure(run), Catch::Contains("summary.json: runs[1]: 'mean_completion_time_s' is missing"));
  run = cellRun();
  run.erase("cars");  // once read as a fixed-count cell of 0 cars
  CHECK_THAT(failure(run), Catch::Contains("runs[1]: 'cars' is missing"));
  run = cellRun();
  run["pauses_ci95"] = "3";
  CHECK_THAT(failure(run), Catch::Contains("'pauses_ci95' is \"3\", not a number"));
  run = cellRun();
  run["miss_reasons"].erase("never_seen_unoccluded");
  CHECK_THAT(failure(run), Catch::Contains("miss_reasons: 'never_seen_unoccluded' is missing"));
  run = cellRun();
  run["mean_reward"] = nullptr;  // a mean of no episodes is written as null
  CHECK(failure(run).empty());
  fs::remove_all(dir);
}

TEST_CASE("report facts: the densities in table order with the flows of the settings, seeds, episodes per policy",
          "[experiment]") {
  ex::ReportInputs in;
  in.settings.traffic.flow_per_lane_vph = {0.0, 250.0, 800.0, 1700.0, 950.0};
  in.settings.traffic.incident_min_s = 30.0;
  for (const char* density : {"high", "none", "low"})
    for (const char* policy : {"ppo", "random"})
      in.cells.push_back({{"density", density}, {"cars", -1}, {"false_cracks", 0}, {"detector", "canny"}, {"policy", policy},
                          {"episodes", policy[0] == 'r' ? 3 : 10}, {"net", "a.net.xml"}, {"seed", 1001}});
  in.congestion.push_back({{"density", "jam"}, {"cars", -1}, {"seed", 7}});
  in.deck = ex::ReportDeck{800.0, 600.0, {100.0, 8, 6}};
  const nlohmann::json f = ex::reportFacts(in);
  CHECK(f["densities"] == nlohmann::json{"none", "low", "high"});
  CHECK(f["flow_per_lane_vph"] == nlohmann::json{{"none", 0.0}, {"low", 250.0}, {"high", 1700.0}, {"jam", 950.0}});
  CHECK(f["incident_duration_s"] == nlohmann::json{{"min", 30.0}, {"max", 300.0}});
  CHECK(f["seeds"] == nlohmann::json{7, 1001});
  CHECK(f["episodes"] == nlohmann::json{{"ppo", {10}}, {"random", {3}}});
  CHECK(f["table_cracks"] == 10);
  CHECK(f["net"] == "a.net.xml");
  CHECK(f["deck"]["cols"] == 8);
  in.cells.back()["net"] = "b.net.xml";
  CHECK_THROWS_WITH(ex::reportFacts(in), Catch::Contains("two nets, a.net.xml and b.net.xml"));
}

TEST_CASE("report inputs: a sweep's runs, JSON lines with notes skipped, errors naming the file", "[experiment]") {
  const fs::path dir = freshDir("inputs");
  write(dir / "summary.json", nlohmann::json{{"tool", "shm_cosim"}, {"runs", {cellRun(), cellRun()}}}.dump());
  CHECK(ex::readSummaryRuns(dir).size() == 2);
  write(dir / "lines.jsonl", "shm_bench: note\n{\"name\": \"a\", \"value\": 1}\n\n{\"name\": \"b\", \"value\": 2}\n");
  CHECK(ex::readJsonLines(dir / "lines.jsonl").size() == 2);
  write(dir / "bad.jsonl", "{\"name\": \"a\"}\n{\"name\": \n");
  CHECK_THROWS_WITH(ex::readJsonLines(dir / "bad.jsonl"), Catch::Contains("bad.jsonl:2: not a JSON object"));
  CHECK_THROWS_WITH(ex::readSummaryRuns(dir / "missing"), Catch::Contains("missing/summary.json"));
  write(dir / "summary.json", R"({"runs": 3})");
  CHECK_THROWS_WITH(ex::readSummaryRuns(dir), Catch::Contains("is not a shm_cosim summary"));
  // A FIFO in a result folder (no writer: reading it would never end) or a device is refused at once.
  fs::remove(dir / "summary.json");
  REQUIRE(::mkfifo((dir / "summary.json").c_str(), 0600) == 0);
  CHECK_THROWS_WITH(ex::readSummaryRuns(dir), Catch::Contains("summary.json': a FIFO (named pipe), not a regular file"));
  CHECK_THROWS_WITH(ex::readJsonLines("/dev/zero"), Catch::Contains("'/dev/zero': a character device"));
  fs::remove_all(dir);
}

TEST_CASE("report: every table file and report.json with the cells and the claims", "[experiment]") {
  const fs::path dir = freshDir("write");
  ex::ReportInputs in;
  for (const char* det : {"canny", "cnn"})
    in.cells.push_back({{"density", "high"}, {"cars", 0}, {"cracks", 10}, {"false_cracks", 0}, {"detector", det},
                        {"policy", "ppo"}, {"episodes", 2}, {"mean_completion_time_s", 100.0}, {"mean_reward", 50.0},
                        {"net", "bridge.net.xml"}, {"seed", 1001}});
  ex::writeReport(in, dir / "report");
  for (const char* t : {"table3_detectors", "table4_canny_false_cracks_x_cars", "table5_cnn_false_cracks_x_cars",
                        "density_canny_false_cracks_x_density", "density_cnn_false_cracks_x_density", "policies_by_density",
                        "miss_reasons"})
    CHECK(fs::is_regular_file(dir / "report" / "tables" / (std::string(t) + ".md")));
  CHECK_FALSE(fs::exists(dir / "report" / "tables" / "congestion.md"));  // no congestion sweeps given
  CHECK(read(dir / "report" / "tables" / "table5_cnn_false_cracks_x_cars.md").starts_with("**Table V: CNN, 10 cracks, PPO policy**"));
  const nlohmann::json j = nlohmann::json::parse(read(dir / "report" / "report.json"));
  CHECK(j["cells"].size() == 2);
  CHECK(j["claims"][0]["verdict"] == "does not hold");  // equal times: no reduction
  CHECK(j["facts"]["detectors"] == nlohmann::json{"canny", "cnn"});
  CHECK(j["facts"]["fixed_cars"] == nlohmann::json{0});
  CHECK(j["facts"]["densities"].empty());  // fixed-count cells only
  CHECK_FALSE(j["facts"].contains("deck"));  // none given
  // A rerun replaces its own earlier report; a folder of other files is refused.
  ex::writeReport(in, dir / "report");
  write(dir / "other.txt", "x");
  CHECK_THROWS_WITH(ex::writeReport(in, dir), Catch::Contains("holds files that no shm_report run wrote"));
  fs::remove_all(dir);
}
