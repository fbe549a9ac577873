#include <catch2/catch.hpp>

#include "deck/crack_map.hpp"
#include "fixture.hpp"

#include <filesystem>
#include <fstream>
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

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("detections are listed in deck and net coordinates", "[deck]") {
  const World w = world();
  const std::vector<Detection> d{{core::Vec2(45, 22.5), {core::Vec2(40, 20), core::Vec2(50, 20), core::Vec2(50, 25), core::Vec2(40, 25)}, 0.9, "crack"},
                                 {core::Vec2(10, 10), {}, 0.4, "odd, \"label\""}};
  const core::Vec2 net = w.model.geometry.frame.toParent(core::Vec2(45, 22.5));
  const std::string csv = detectionsCsv(d, w.model.geometry.frame);
  std::istringstream lines(csv);
  std::string header, first, second;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  CHECK(header == "id,label,confidence,deck_x,deck_y,net_x,net_y,min_x,min_y,max_x,max_y,crop");
  char buf[128];
  std::snprintf(buf, sizeof buf, "0,crack,0.9000,45.000,22.500,%.3f,%.3f,40.000,20.000,50.000,25.000,crops/detection_0000.png",
                net.x(), net.y());
  CHECK(first == buf);
  CHECK(second.rfind("1,\"odd, \"\"label\"\"\",0.4000,10.000,10.000,", 0) == 0);

  const std::string geo = detectionsGeoJson(d, w.model.geometry.frame);
  CHECK(geo.find("\"type\":\"FeatureCollection\"") != std::string::npos);
  CHECK(geo.find("\"type\":\"Polygon\"") != std::string::npos);
  CHECK(geo.find("\"type\":\"Point\"") != std::string::npos);
  std::snprintf(buf, sizeof buf, "\"net_x\":%.3f,\"net_y\":%.3f", net.x(), net.y());
  CHECK(geo.find(buf) != std::string::npos);
  CHECK(geo.find("\"label\":\"odd, \\\"label\\\"\"") != std::string::npos);
  // The polygon ring is closed: its first corner (deck (40, 20)) appears twice.
  const core::Vec2 c0 = w.model.geometry.frame.toParent(core::Vec2(40, 20));
  std::snprintf(buf, sizeof buf, "[%.3f,%.3f]", c0.x(), c0.y());
  const auto p1 = geo.find(buf);
  REQUIRE(p1 != std::string::npos);
  CHECK(geo.find(buf, p1 + 1) != std::string::npos);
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
  writeCrackMap(dir.string(), w.model, w.texture, w.truth, d, path);
  CHECK(std::filesystem::exists(dir / "crack_map.png"));
  CHECK(std::filesystem::exists(dir / "crops" / "detection_0000.png"));
  CHECK(slurp(dir / "detections.csv") == detectionsCsv(d, w.model.geometry.frame));
  CHECK(slurp(dir / "detections.geojson") == detectionsGeoJson(d, w.model.geometry.frame));
  std::filesystem::remove_all(dir);
}
