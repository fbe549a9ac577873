#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "gradcheck.hpp"
#include "nn/pool.hpp"

using namespace shm::nn;

TEST_CASE("maxpool takes the window maximum per channel", "[nn]") {
  MaxPool2d<double> pool(Shape{1, 4, 4}, 2);
  REQUIRE(pool.outShape() == Shape{1, 2, 2});
  Mat<double> x(16, 1), y;
  for (int i = 0; i < 16; ++i) x(i, 0) = (i * 7) % 16;  // a permutation of 0..15
  pool.forward(x, y);
  CHECK(y(0, 0) == 12);  // x(0), x(1), x(4), x(5) = 0, 7, 12, 3
  for (int oy = 0; oy < 2; ++oy)
    for (int ox = 0; ox < 2; ++ox) {
      double m = -1;
      for (int ky = 0; ky < 2; ++ky)
        for (int kx = 0; kx < 2; ++kx) m = std::max(m, x((2 * oy + ky) * 4 + 2 * ox + kx, 0));
      CHECK(y(oy * 2 + ox, 0) == m);
    }
}

TEST_CASE("maxpool gradients match finite differences, overlapping windows too", "[nn]") {
  shm::core::Rng rng(21);
  MaxPool2d<double> a(Shape{3, 6, 6}, 2);
  test::checkLayer(a, test::randn(3 * 36, 2, rng), rng);
  MaxPool2d<double> b(Shape{2, 7, 5}, 3, 2);
  REQUIRE(b.outShape() == Shape{2, 3, 2});
  test::checkLayer(b, test::randn(2 * 35, 2, rng), rng);
  CHECK_THROWS_AS(MaxPool2d<double>(Shape{1, 2, 2}, 3), shm::core::Error);
}

TEST_CASE("global average pool averages each channel and its gradient spreads evenly", "[nn]") {
  shm::core::Rng rng(22);
  GlobalAvgPool<double> g(Shape{3, 4, 5});
  const Mat<double> x = test::randn(60, 2, rng);
  Mat<double> y;
  g.forward(x, y);
  CHECK(y(1, 1) == Approx(x.col(1).segment(20, 20).mean()));
  test::checkLayer(g, x, rng);
}
