// shm_report as make_results.sh runs it: on a real shm_cosim summary it writes report.json with the
// facts of the runs (the deck and grid of the net, the flows and incident durations of the config the
// sweeps ran with); a summary.json with any setting or figure removed fails with one line naming the
// file, the cell and the key, and writes nothing.

#include <catch2/catch.hpp>

#include "run_tool.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

using shm::test::Result;

// shm_report prints no progress, so it has no --quiet: the shell drops the one runTool adds.
Result report(const std::string& args) { return shm::test::runTool("sh -c 'shift; exec " SHM_REPORT " \"$@\"' sh", args); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("shm_report: report.json states the runs' deck, flows and incidents, and a summary missing a key fails naming it",
          "[apps]") {
  const fs::path dir = shm::test::scratch("shm_report", "schema");
  const fs::path cfg = dir / "runs.yaml";
  std::ofstream(cfg) << "traffic:\n  backend: none\n  density: none\n  flow_per_lane_vph:\n    none: 120\n"
                        "  incident_duration_s:\n    min: 40\n    max: 90\ncamera:\n  frame_px: 64\n";
  const Result cells = shm::test::runTool(SHM_COSIM, "--config " + cfg.string() + " --policy lawnmower --cracks 1 --episodes 1 --out " +
                                                         (dir / "cells").string());
  REQUIRE(cells.code == 0);

  const Result ok = report("--cells " + (dir / "cells").string() + " --config " + cfg.string() + " --out " + (dir / "out").string());
  REQUIRE(ok.code == 0);
  const nlohmann::json facts = nlohmann::json::parse(slurp(dir / "out" / "report.json"))["facts"];
  CHECK(facts["deck"] == nlohmann::json{{"length_m", 800.0}, {"breadth_m", 600.0}, {"cell_m", 100.0}, {"cols", 8}, {"rows", 6}});
  CHECK(facts["densities"] == nlohmann::json{"none"});
  CHECK(facts["flow_per_lane_vph"] == nlohmann::json{{"none", 120.0}});
  CHECK(facts["incident_duration_s"] == nlohmann::json{{"min", 40.0}, {"max", 90.0}});
  CHECK(facts["policies"] == nlohmann::json{"lawnmower"});
  CHECK(facts["episodes"] == nlohmann::json{{"lawnmower", {1}}});

  const nlohmann::json summary = nlohmann::json::parse(slurp(dir / "cells" / "summary.json"));
  const nlohmann::json run = summary["runs"][0];
  // Written beside the codec's keys: summaries made before the seed ranges and the lower bound lack
  // them, the paired figures come with some sweeps only (a reference, an oracle, a lower bound), and
  // the close-up figures with cells that take close-ups (a summary without `closeups` is one without
  // them; with it, its time and share are required).
  const std::set<std::string> optional = {"seed_range", "mean_lower_bound_s", "mean_lower_bound_s_ci95",
                                          "over_bound", "over_oracle", "paired", "closeups", "width_error",
                                          "rejected_at_closeup"};
  int removed = 0;
  auto failsNaming = [&](const nlohmann::json& broken, const std::string& key) {
    fs::create_directories(dir / "broken");
    fs::remove_all(dir / "bad");
    std::ofstream(dir / "broken" / "summary.json") << nlohmann::json{{"runs", {broken}}}.dump();
    const Result r = report("--cells " + (dir / "broken").string() + " --out " + (dir / "bad").string());
    INFO(key << ": " << r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find("broken/summary.json: runs[0]") != std::string::npos);
    CHECK(r.err.find("'" + key + "' is missing") != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(dir / "bad"));
    ++removed;
  };
  for (const auto& [key, value] : run.items()) {
    if (optional.count(key)) continue;
    nlohmann::json broken = run;
    broken.erase(key);
    failsNaming(broken, key);
    if (value.is_object())
      for (const auto& [inner, count] : value.items()) {
        if (optional.count(inner)) continue;
        nlohmann::json part = run;
        part[key].erase(inner);
        failsNaming(part, inner);
      }
  }
  CHECK(removed > 40);  // every setting, figure and interval of the cell
  fs::remove_all(dir);
}
