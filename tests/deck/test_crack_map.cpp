#include <catch2/catch.hpp>

#include "deck/crack_map.hpp"
#include "fixture.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

using namespace shm;
using namespace shm::deck;

namespace {

struct World {
  DeckModel model;
  GroundTruth truth;
  DeckTexture texture;
};

World world() {
  config::DeckConfig dc;
  dc.cell_size_m = 25;
  World w{buildDeckModel(test::rectangleDeck(100, 50), dc, 25), {}, {}};
  Crack c;
  c.spine = {{core::Vec2(40, 20), core::Vec2(50, 25)}};
  c.marking.strokes = {Stroke{c.spine[0], {0.5, 0.5}, 30, 0.9}};
  w.truth.cracks.push_back(c);
  w.texture = renderDeckTexture(w.model, w.truth, 0.25, 1);
  return w;
}

// Near Austin, so that a wrong axis order or a missed offset lands far from it.
geo::GeoReference austin() {
  config::GeoConfig g;
  g.origin_lon_deg = -97.7489;
  g.origin_lat_deg = 30.2619;
  return geo::GeoReference::tangentPlane(g);
}

// What a command prints on stdout.
std::string run(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  REQUIRE(pipe);
  std::string out;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, pipe.get())) > 0;) out.append(buf, n);
  return out;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("detections are listed in deck and net coordinates", "[deck]") {
  const World w = world();
  const std::vector<Detection> d{{core::Vec2(45, 22.5), {core::Vec2(40, 20), core::Vec2(50, 20), core::Vec2(50, 25), core::Vec2(40, 25)}, 0.9, "crack", 9.5, 0.42, M_PI / 4},
                                 {core::Vec2(10, 10), {}, 0.4, "odd, \"label\""}};
  const core::Vec2 net = w.model.geometry.frame.toParent(core::Vec2(45, 22.5));
  const std::string csv = detectionsCsv(d, w.model.geometry.frame);
  std::istringstream lines(csv);
  std::string header, first, second;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  CHECK(header == "id,label,confidence,deck_x,deck_y,net_x,net_y,min_x,min_y,max_x,max_y,crop,length_m,width_m,heading_deg");
  char buf[128];
  std::snprintf(buf, sizeof buf, "0,crack,0.9000,45.000,22.500,%.3f,%.3f,40.000,20.000,50.000,25.000,crops/detection_0000.png,9.500,"
                "0.420,45.00",
                net.x(), net.y());
  CHECK(first == buf);
  CHECK(second.rfind("1,\"odd, \"\"label\"\"\",0.4000,10.000,10.000,", 0) == 0);

  const geo::GeoReference ref = austin();
  const std::string geo = detectionsGeoJson(d, w.model.geometry.frame, ref);
  CHECK(geo.find("\"type\":\"FeatureCollection\"") != std::string::npos);
  CHECK(geo.find("\"type\":\"Polygon\"") != std::string::npos);
  CHECK(geo.find("\"type\":\"Point\"") != std::string::npos);
  std::snprintf(buf, sizeof buf, "\"deck_x\":45.000,\"deck_y\":22.500,\"net_x\":%.3f,\"net_y\":%.3f", net.x(), net.y());
  CHECK(geo.find(buf) != std::string::npos);
  CHECK(geo.find("\"label\":\"odd, \\\"label\\\"\"") != std::string::npos);
  CHECK(geo.find("\"length_m\":9.500,\"width_m\":0.420,\"heading_deg\":45.00") != std::string::npos);
  // Coordinates are longitude, latitude: the point detection where the geo-reference puts it.
  const core::Vec2 ll = ref.lonLat(w.model.geometry.frame.toParent(core::Vec2(10, 10)));
  std::snprintf(buf, sizeof buf, "\"coordinates\":[%.7f,%.7f]", ll.x(), ll.y());
  CHECK(geo.find(buf) != std::string::npos);
  // The polygon ring is closed: its first corner appears twice.
  const auto ring = geo.find("[[[") + 2;
  const std::string corner = geo.substr(ring, geo.find(']', ring) - ring + 1);
  CHECK(geo.find(corner, ring + 1) != std::string::npos);
}

TEST_CASE("cells: skipped while queued, else complete or unfinished; visits along the path", "[deck]") {
  const World w = world();  // 4 x 2 cells of 25 m
  std::vector<char> complete(8, 0), queued(8, 0);
  complete[0] = complete[1] = complete[2] = 1;
  queued[5] = 1;
  // Base (0,0), pause there, on to (1,0), back to (0,0), then (0,1) and (1,1).
  const std::vector<Cell> path{{0, 0}, {0, 0}, {1, 0}, {0, 0}, {0, 1}, {1, 1}};
  const std::vector<SurveyCell> cells = surveyCells(w.model, complete, queued, path);
  REQUIRE(cells.size() == 8);
  CHECK(cells[0].outcome == CellOutcome::Complete);
  CHECK(cells[0].visits == 2);
  CHECK(cells[1].visits == 1);
  CHECK(cells[3].outcome == CellOutcome::Unfinished);
  CHECK(cells[3].visits == 0);
  CHECK(cells[5].outcome == CellOutcome::Skipped);
  CHECK(std::string(toString(cells[5].outcome)) == "skipped");
}

TEST_CASE("cells: skipped then completed on a revisit, and given up for traffic", "[deck]") {
  const World w = world();  // 4 x 2 cells of 25 m
  std::vector<char> complete(8, 0), queued(8, 0), given_up(8, 0), revisited(8, 0);
  complete[0] = complete[1] = 1;
  revisited[1] = 1;
  given_up[2] = 1;
  const std::vector<SurveyCell> cells = surveyCells(w.model, complete, queued, {{0, 0}}, given_up, revisited);
  CHECK(cells[0].outcome == CellOutcome::Complete);
  CHECK(cells[1].outcome == CellOutcome::Revisited);
  CHECK(std::string(toString(cells[1].outcome)) == "revisited");
  CHECK(cells[2].outcome == CellOutcome::GivenUp);
  CHECK(std::string(toString(cells[2].outcome)) == "given_up");
  CHECK(cells[3].outcome == CellOutcome::Unfinished);
}

TEST_CASE("GDAL reads the GeoJSON as WGS84 features at the geo-reference", "[deck]") {
  const World w = world();
  const std::vector<Detection> d{{core::Vec2(45, 22.5), {core::Vec2(40, 20), core::Vec2(50, 20), core::Vec2(50, 25), core::Vec2(40, 25)}, 0.9, "crack", 9.5, 0.42, M_PI / 4},
                                 {core::Vec2(10, 10), {}, 0.4, "vehicle"}};
  std::vector<char> complete(8, 1), queued(8, 0);
  queued[7] = 1, complete[7] = 0;
  const std::vector<Cell> path{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {2, 1}, {3, 1}};
  const core::Polyline line{core::Vec2(12.5, 12.5), core::Vec2(87.5, 12.5), core::Vec2(87.5, 37.5)};
  const auto dir = std::filesystem::temp_directory_path() / "shm_deck_test_geojson";
  std::filesystem::create_directories(dir);
  const geo::GeoReference ref = austin();
  std::ofstream(dir / "detections.geojson") << detectionsGeoJson(d, w.model.geometry.frame, ref);
  std::ofstream(dir / "survey.geojson") << surveyGeoJson(w.model, surveyCells(w.model, complete, queued, path), line, ref);

  const std::string det = run("ogrinfo -ro -al " + (dir / "detections.geojson").string() + " 2>&1");
  INFO(det);
  CHECK_THAT(det, Catch::Matchers::Contains("Layer name: detections"));
  CHECK_THAT(det, Catch::Matchers::Contains("Feature Count: 2"));
  CHECK_THAT(det, Catch::Matchers::Contains("WGS 84"));
  CHECK_THAT(det, Catch::Matchers::Contains("label (String) = vehicle"));
  CHECK_THAT(det, Catch::Matchers::Contains("POLYGON ((-97.738"));
  CHECK_THAT(det, Catch::Matchers::Contains("POINT (-97.738"));
  const std::string survey = run("ogrinfo -ro -al -where \"kind='cell' AND state='skipped'\" " + (dir / "survey.geojson").string() + " 2>&1");
  INFO(survey);
  CHECK_THAT(survey, Catch::Matchers::Contains("Feature Count: 1"));
  CHECK_THAT(survey, Catch::Matchers::Contains("col (Integer) = 3"));
  CHECK_THAT(survey, Catch::Matchers::Contains("revisited (Integer(Boolean)) = 1"));
  const std::string all = run("ogrinfo -ro -al -so " + (dir / "survey.geojson").string() + " 2>&1");
  INFO(all);
  CHECK_THAT(all, Catch::Matchers::Contains("Feature Count: 10"));  // deck, 8 cells, path
  std::filesystem::remove_all(dir);
}

TEST_CASE("the crack map shows truth, detections and path, files are written", "[deck]") {
  const World w = world();
  const std::vector<Detection> d{{core::Vec2(45, 22.5), {core::Vec2(40, 20), core::Vec2(50, 20), core::Vec2(50, 25), core::Vec2(40, 25)}, 0.9, "crack"}};
  const core::Polyline path{core::Vec2(12.5, 12.5), core::Vec2(87.5, 12.5), core::Vec2(87.5, 37.5)};
  const Image map = crackMapImage(w.model, w.texture, w.truth, d, path, 200);
  REQUIRE(map.width == 200);
  REQUIRE(map.height == 100);  // 0.5 m per map pixel
  CHECK(int(map.at(45, 90, 1)) > 200);  // crack spine at (45.25, 22.75): green
  CHECK(int(map.at(45, 90, 0)) < 100);
  CHECK(int(map.at(38, 90, 0)) > 200);  // detection box edge, drawn 1 m outside it at y = 19: red
  CHECK(int(map.at(38, 90, 1)) < 100);
  CHECK(int(map.at(25, 120, 2)) > 200); // path at y = 12.5: blue
  const Image crop = detectionCrop(w.texture, d[0], 2.0);
  CHECK(crop.width == 56);   // (10 + 4) m / 0.25
  CHECK(crop.height == 36);

  const auto dir = std::filesystem::temp_directory_path() / "shm_deck_test_crack_map";
  std::filesystem::remove_all(dir);
  const std::vector<SurveyCell> cells = surveyCells(w.model, std::vector<char>(8, 1), std::vector<char>(8, 0), {{0, 0}, {3, 0}});
  const std::vector<MissRow> misses{{0, CrackKind::Forked, 6.0, 0.4, 2.0, {3, 0, 0.42, false, false}, MissReason::FrameBorder}};
  writeCrackMap(dir.string(), w.model, w.texture, w.truth, d, path, cells, austin(), misses);
  CHECK(std::filesystem::exists(dir / "crack_map.png"));
  CHECK(std::filesystem::exists(dir / "crops" / "detection_0000.png"));
  CHECK(slurp(dir / "detections.csv") == detectionsCsv(d, w.model.geometry.frame));
  CHECK(slurp(dir / "detections.geojson") == detectionsGeoJson(d, w.model.geometry.frame, austin()));
  CHECK(slurp(dir / "survey.geojson") == surveyGeoJson(w.model, cells, path, austin()));
  CHECK(slurp(dir / "misses.csv") == missesCsv(misses));
  std::filesystem::remove_all(dir);
}
