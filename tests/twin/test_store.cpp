#include "twin/store.hpp"

#include "core/error.hpp"
#include "run_fixture.hpp"

#include <catch2/catch.hpp>
#include <sqlite3.h>

#include <filesystem>

using namespace shm;
namespace fs = std::filesystem;
using twin::test::writeRun;

namespace {

struct TempDir {
  fs::path path;
  TempDir() : path(fs::temp_directory_path() / ("twin_store_" + std::to_string(::getpid()) + "_" + std::to_string(counter()++))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  static int& counter() {
    static int n = 0;
    return n;
  }
};

std::string sqlOne(const fs::path& db, const std::string& sql) {
  sqlite3* h = nullptr;
  sqlite3_open(db.c_str(), &h);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(h, sql.c_str(), -1, &s, nullptr);
  std::string out;
  if (sqlite3_step(s) == SQLITE_ROW && sqlite3_column_text(s, 0)) out = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
  sqlite3_finalize(s);
  sqlite3_close(h);
  return out;
}

}  // namespace

TEST_CASE("two ingested surveys round-trip: surveys, cells, tracked cracks with history", "[twin]") {
  TempDir t;
  const fs::path gpkg = t.path / "bridge.gpkg";
  writeRun(t.path / "s0", {{50, 50, 10, 8, 0.6}, {150, 30, 80, 5, 0.3}}, 1);
  writeRun(t.path / "s1", {{50.5, 50, 11, 8.5, 0.75}}, 2, 0.0, true);
  const twin::IngestResult a = twin::ingest(gpkg.string(), twin::readRunFolder((t.path / "s0").string()), "2026-01-01");
  CHECK(a.added);
  CHECK(a.new_cracks == 2);
  const twin::IngestResult b = twin::ingest(gpkg.string(), twin::readRunFolder((t.path / "s1").string()), "2026-04-01");
  CHECK(b.added);
  CHECK(b.new_cracks == 0);
  CHECK(b.crack_of_detection == std::vector<int>{a.crack_of_detection[0]});

  const twin::TwinSnapshot s = twin::readTwin(gpkg.string());
  REQUIRE(s.surveys.size() == 2);
  CHECK(s.surveys[1].date == "2026-04-01");
  CHECK(s.surveys[1].day == 90.0);
  CHECK(s.surveys[1].cells_not_inspected == 1);
  CHECK(s.surveys[0].policy == "lawnmower");
  REQUIRE(s.cells.size() == 2);
  CHECK(s.cells[1].states == std::vector<std::string>{"complete", "given_up"});
  REQUIRE(s.cracks.size() == 2);
  CHECK(s.cracks[0].history.size() == 2);
  CHECK(s.cracks[0].history[1].width_m == 0.75);
  CHECK(s.cracks[0].width_rate_per_year == Approx(std::log(0.75 / 0.6) / (90 / 365.25)));
  CHECK(s.cracks[1].state == twin::TrackState::NotSeen);

  // A GeoPackage: header, contents, geometry columns, and an intact file.
  CHECK(sqlOne(gpkg, "PRAGMA application_id") == std::to_string(0x47504B47));
  CHECK(sqlOne(gpkg, "PRAGMA user_version") == "10200");
  CHECK(sqlOne(gpkg, "SELECT count(*) FROM gpkg_contents") == "7");
  CHECK(sqlOne(gpkg, "SELECT count(*) FROM gpkg_geometry_columns") == "4");
  CHECK(sqlOne(gpkg, "SELECT count(*) FROM gpkg_spatial_ref_sys WHERE srs_id IN (-1, 0, 4326)") == "3");
  CHECK(sqlOne(gpkg, "SELECT count(*) FROM detections") == "3");
  CHECK(sqlOne(gpkg, "PRAGMA integrity_check") == "ok");
}

TEST_CASE("the same run twice is a no-op; another bridge and an earlier date are refused", "[twin]") {
  TempDir t;
  const fs::path gpkg = t.path / "bridge.gpkg";
  writeRun(t.path / "s0", {{50, 50, 10, 8, 0.4}}, 1);
  writeRun(t.path / "other", {{50, 50, 10, 8, 0.4}}, 3, 0.01);
  writeRun(t.path / "s1", {{50, 50, 10, 8, 0.4}}, 4);
  const twin::RunFolder s0 = twin::readRunFolder((t.path / "s0").string());
  CHECK(twin::ingest(gpkg.string(), s0, "2026-01-01").added);
  const twin::IngestResult again = twin::ingest(gpkg.string(), s0, "2026-06-01");
  CHECK_FALSE(again.added);
  CHECK(again.survey_id == 0);
  CHECK_THROWS_WITH(twin::ingest(gpkg.string(), twin::readRunFolder((t.path / "other").string()), "2026-02-01"),
                    Catch::Contains("another bridge"));
  CHECK_THROWS_WITH(twin::ingest(gpkg.string(), twin::readRunFolder((t.path / "s1").string()), "2025-12-01"),
                    Catch::Contains("before the twin's last survey"));
  CHECK(twin::readTwin(gpkg.string()).surveys.size() == 1);
  CHECK(sqlOne(gpkg, "PRAGMA integrity_check") == "ok");
}

TEST_CASE("a twin of a newer schema, a foreign SQLite file and a bad date are refused", "[twin]") {
  TempDir t;
  const fs::path gpkg = t.path / "bridge.gpkg";
  writeRun(t.path / "s0", {{50, 50, 10, 8, 0.4}}, 1);
  const twin::RunFolder s0 = twin::readRunFolder((t.path / "s0").string());
  twin::ingest(gpkg.string(), s0, "2026-01-01");
  sqlOne(gpkg, "UPDATE twin_meta SET value = '99' WHERE key = 'schema_version'");
  CHECK_THROWS_WITH(twin::readTwin(gpkg.string()), Catch::Contains("newer than this shm_twin reads"));
  writeRun(t.path / "s1", {}, 2);
  CHECK_THROWS_WITH(twin::ingest(gpkg.string(), twin::readRunFolder((t.path / "s1").string()), "2026-02-01"),
                    Catch::Contains("schema version 99"));

  const fs::path foreign = t.path / "foreign.sqlite";
  sqlOne(foreign, "CREATE TABLE x (a)");
  CHECK_THROWS_WITH(twin::ingest(foreign.string(), s0, "2026-01-01"), Catch::Contains("not a GeoPackage twin"));
  CHECK_THROWS_WITH(twin::ingest((t.path / "new.gpkg").string(), s0, "2026-13-01"), Catch::Contains("YYYY-MM-DD"));
  CHECK(twin::dateOf(twin::dayNumber("2024-02-29", "d") + 366) == "2025-03-01");
}

TEST_CASE("a run folder with two cells or no crack map is refused naming it", "[twin]") {
  TempDir t;
  writeRun(t.path / "s0", {}, 1);
  fs::create_directories(t.path / "s0" / "second" / "crack_map");
  std::ofstream(t.path / "s0" / "second" / "crack_map" / "detections.csv") << "id\n";
  CHECK_THROWS_WITH(twin::readRunFolder((t.path / "s0").string()), Catch::Contains("holds 2 crack maps"));
  CHECK_THROWS_WITH(twin::readRunFolder((t.path / "none").string()), Catch::Contains("does not exist"));
}

TEST_CASE("a run folder whose GeoJSON misses a detection of its CSV is refused", "[twin]") {
  TempDir t;
  writeRun(t.path / "s0", {{50, 50, 10, 8, 0.6}}, 1);
  std::ofstream(t.path / "s0" / "density-none_cracks-5_false-0_canny_lawnmower" / "crack_map" / "detections.geojson")
      << R"({"type":"FeatureCollection","features":[]})";
  CHECK_THROWS_WITH(twin::readRunFolder((t.path / "s0").string()), Catch::Contains("no feature for detection 0"));
}
