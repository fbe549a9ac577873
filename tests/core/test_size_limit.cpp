#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "core/size_limit.hpp"

using namespace shm::core;

TEST_CASE("counts along an extent are whole, at least 1, and never overflow", "[core]") {
  CHECK(countAlong(800.0, 100.0, 1e-6) == 8.0);
  CHECK(countAlong(800.0000001, 100.0, 1e-6) == 8.0);  // float noise grows no sliver
  CHECK(countAlong(801.0, 100.0, 1e-6) == 9.0);
  CHECK(countAlong(0.0, 100.0, 1e-6) == 1.0);
  CHECK(countAlong(800.0, 1e-300, 0.0) > 1e300);
}

TEST_CASE("a size over its limit is one line naming what produced it and the limit", "[core]") {
  const SizeCheck grid{"deck", "survey grid", "deck.cell_size_m = 1 m", 800, 600, 0.0, 1e5, "limits.max_grid_cells"};
  CHECK_THROWS_WITH(requireWithin(grid), "deck: deck.cell_size_m = 1 m give a survey grid of 800 x 600 (480000 cells), "
                                         "over limits.max_grid_cells = 1e+05");
  SizeCheck fits = grid;
  fits.limit = 480000;
  CHECK_NOTHROW(requireWithin(fits));
  const SizeCheck image{"dataset", "decoded image", "a.png (32000 x 32000 px)", 32000, 32000, 3.0, 64.0, "limits.max_image_mb"};
  CHECK_THROWS_WITH(requireWithin(image), Catch::Contains("(3.07e+03 MB), over limits.max_image_mb = 64"));
}
