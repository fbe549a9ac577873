// shm_twin as a user runs it: a short campaign into a twin file, ingest, report, and one-line errors.

#include <catch2/catch.hpp>

#include "run_tool.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

shm::test::Result run(const std::string& args) { return shm::test::runTool(SHM_TWIN, args); }

nlohmann::json readJson(const fs::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}

}  // namespace

TEST_CASE("a short campaign fills the twin and scores it; ingest again is a no-op; the report follows", "[apps]") {
  const fs::path dir = shm::test::scratch("shm_twin", "campaign");
  const std::string gpkg = (dir / "bridge.gpkg").string();
  const shm::test::Result c = run("campaign " + gpkg + " --surveys 3 --interval-days 120 --out " + (dir / "c").string() +
                                  " --density none --cracks 3 --seed 5");
  INFO(c.err);
  REQUIRE(c.code == 0);
  const nlohmann::json t = readJson(dir / "c" / "tracking.json");
  for (const char* key : {"identity_switch_fraction", "new_crack_recall", "false_new_cracks_per_survey", "growth_rate_error"})
    CHECK(t.contains(key));
  CHECK(t["surveys"] == 3);
  CHECK(t["real_cracks_found"].get<int>() >= 3);
  CHECK(t["identity_switch_fraction"].get<double>() == 0.0);
  CHECK(readJson(dir / "c" / "truth.json")["surveys"].size() == 3);
  CHECK(fs::exists(dir / "c" / "surveys" / "survey_02" / "summary.json"));

  // The first survey's run again: already in the twin.
  const shm::test::Result again = run("ingest " + gpkg + " " + (dir / "c" / "surveys" / "survey_00").string());
  CHECK(again.code == 0);

  const shm::test::Result r = run("report " + gpkg + " --out " + (dir / "r").string());
  INFO(r.err);
  REQUIRE(r.code == 0);
  const nlohmann::json rep = readJson(dir / "r" / "report.json");
  CHECK(rep["surveys"] == 3);
  CHECK(rep["cracks"].size() >= 3);
  CHECK(rep["last_survey"]["date"] == "2026-09-02");
  for (const char* f : {"report.md", "change_map.png", "plots/crack_widths.png"}) CHECK(fs::file_size(dir / "r" / f) > 100);
  fs::remove_all(dir);
}

TEST_CASE("shm_twin's bad input is one line naming it, exit 2", "[apps]") {
  const fs::path dir = shm::test::scratch("shm_twin", "bad");
  const shm::test::Result list = run("campaign " + (dir / "t.gpkg").string() + " --surveys 2 --interval-days 90 --out " +
                                     (dir / "o").string() + " --density low,high");
  CHECK(list.code == 2);
  CHECK(list.err.find("--density") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "o"));
  const shm::test::Result missing = run("ingest " + (dir / "t.gpkg").string() + " " + (dir / "nothing").string());
  CHECK(missing.code == 2);
  CHECK(missing.err.find("does not exist") != std::string::npos);
  const shm::test::Result date = run("ingest " + (dir / "t.gpkg").string() + " " + dir.string() + " --date 2026-1-1");
  CHECK(date.code == 2);
  CHECK(date.err.find("--date") != std::string::npos);
  const shm::test::Result report = run("report " + (dir / "none.gpkg").string() + " --out " + (dir / "r").string());
  CHECK(report.code == 2);
  CHECK(report.err.find("does not exist") != std::string::npos);
  const shm::test::Result sub = run("");
  CHECK(sub.code == 2);
  fs::remove_all(dir);
}
