#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "deck/deck_model.hpp"
#include "fixture.hpp"

#include <cmath>

using namespace shm;
using namespace shm::deck;

TEST_CASE("paper deck: 100 m footprint cells tile 800 x 600 m into 8 x 6", "[deck]") {
  config::DeckConfig cfg;
  cfg.coverage_resolution_m = 2.0;  // coarse keeps the test fast; the grid does not depend on it
  const DeckModel m = buildDeckModel(test::rectangleDeck(800, 600), cfg, 100.0);
  CHECK(m.grid.cols == 8);
  CHECK(m.grid.rows == 6);
  CHECK(m.grid.cell_m == 100.0);
  CHECK(m.surveyableCount() == 48);
  CHECK(m.base == Cell{0, 0});
  CHECK(m.mask.width == 400);
  CHECK(m.mask.height == 300);
  CHECK(m.deck_pixels[0] == 50 * 50);
}

TEST_CASE("only cells with deck area are surveyable, base at the nearest deck corner", "[deck]") {
  // An L-shaped deck: the lower-left 100 x 100 m cell has no deck.
  core::BridgeGeometry g = test::rectangleDeck(300, 200);
  g.area = {{core::Vec2(100, 0), core::Vec2(300, 0), core::Vec2(300, 200), core::Vec2(100, 200)},
            {core::Vec2(0, 100), core::Vec2(100, 100), core::Vec2(100, 200), core::Vec2(0, 200)}};
  config::DeckConfig cfg;
  cfg.cell_size_m = 100.0;
  const DeckModel m = buildDeckModel(g, cfg, 50.0);
  CHECK(m.grid.cols == 3);
  CHECK(m.grid.rows == 2);
  CHECK_FALSE(m.surveyable[m.grid.index({0, 0})]);
  CHECK(m.surveyableCount() == 5);
  CHECK((m.base == Cell{1, 0} || m.base == Cell{0, 1}));
  CHECK(m.onDeck(core::Vec2(50, 150)));
  CHECK_FALSE(m.onDeck(core::Vec2(50, 50)));
  CHECK(m.grid.cellOf(core::Vec2(250, 199)) == Cell{2, 1});
  CHECK(m.grid.centre({2, 1}) == core::Vec2(250, 150));
}

TEST_CASE("a deck without area is refused", "[deck]") {
  core::BridgeGeometry g = test::rectangleDeck(100, 50);
  g.area.clear();
  CHECK_THROWS_AS(buildDeckModel(g, config::DeckConfig{}, 100.0), core::Error);
}

TEST_CASE("a survey grid or coverage raster over its limit is one error naming the keys", "[deck]") {
  const core::BridgeGeometry g = test::rectangleDeck(800, 600);
  auto errorOf = [&](const config::DeckConfig& dc, double footprint) {
    try {
      buildDeckModel(g, dc, footprint);
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // uav.scan_range_m 0.01 m: 80000 x 60000 cells, more than an int holds as a product.
  std::string msg = errorOf(config::DeckConfig{}, 0.01);
  CHECK_THAT(msg, Catch::Contains("uav.scan_range_m"));
  CHECK_THAT(msg, Catch::Contains("limits.max_grid_cells"));
  CHECK_THAT(msg, Catch::Contains("80000 x 60000 (4800000000 cells)"));
  config::DeckConfig dc;
  dc.cell_size_m = 1e-9;  // sides beyond INT_MAX too
  CHECK_THAT(errorOf(dc, 100.0), Catch::Contains("deck.cell_size_m"));
  dc = {};
  dc.coverage_resolution_m = 1e-6;  // 4.8e17 pixels
  msg = errorOf(dc, 100.0);
  CHECK_THAT(msg, Catch::Contains("deck.coverage_resolution_m"));
  CHECK_THAT(msg, Catch::Contains("limits.max_raster_mb"));
  CHECK(msg.find('\n') == std::string::npos);
  // The limit is the setting: a grid the default allows is refused under a lower one.
  config::LimitsConfig tight;
  tight.max_grid_cells = 47;
  dc.coverage_resolution_m = 2.0;
  CHECK_THROWS_WITH(buildDeckModel(g, dc, 100.0, tight), Catch::Contains("48 cells"));
  tight.max_grid_cells = 48;
  CHECK(buildDeckModel(g, dc, 100.0, tight).grid.count() == 48);
}

TEST_CASE("the survey grid follows the camera footprint, also when camera.fov_deg sets it", "[deck]") {
  const core::BridgeGeometry g = test::rectangleDeck(800, 600);
  config::UavConfig uav;
  config::CameraConfig cam;
  CHECK(surveyGrid(g, config::DeckConfig{}, uav, cam, {}).cols == 8);  // 100 m scan range
  cam.fov_deg = 2.0 * std::atan(0.5) * 180.0 / M_PI;  // a 50 m footprint from 50 m, whatever uav.scan_range_m says
  const Grid grid = surveyGrid(g, config::DeckConfig{}, uav, cam, {});
  CHECK(grid.cell_m == Approx(50.0));
  CHECK(grid.cols == 16);
  CHECK(grid.rows == 12);
  config::DeckConfig dc;
  dc.cell_size_m = 200.0;
  CHECK(surveyGrid(g, dc, uav, cam, {}).count() == 12);
  dc.coverage_resolution_m = 2.0;
  CHECK(buildDeckModel(g, dc, 50.0).grid.count() == surveyGrid(g, dc, 50.0).count());
}
