#include <catch2/catch.hpp>

#include "gradcheck.hpp"
#include "nn/activation.hpp"

using namespace shm::nn;

TEST_CASE("relu clamps negatives and passes gradient only where positive", "[nn]") {
  ReLU<double> r(Shape{4, 1, 1});
  Mat<double> x(4, 1), y, dx;
  x << -1, 0, 2, -3;
  r.forward(x, y);
  CHECK(y(0, 0) == 0);
  CHECK(y(2, 0) == 2);
  r.backward(x, y, Mat<double>::Ones(4, 1), &dx, true);
  CHECK(dx(0, 0) == 0);
  CHECK(dx(1, 0) == 0);
  CHECK(dx(2, 0) == 1);
  shm::core::Rng rng(31);
  ReLU<double> r2(Shape{2, 3, 3});
  test::checkLayer(r2, test::randn(18, 3, rng), rng);
}

TEST_CASE("flatten keeps the data and changes the shape", "[nn]") {
  Flatten<double> f(Shape{2, 3, 4});
  CHECK(f.outShape() == Shape{24, 1, 1});
  shm::core::Rng rng(32);
  const Mat<double> x = test::randn(24, 2, rng);
  Mat<double> y;
  f.forward(x, y);
  CHECK(y == x);
  test::checkLayer(f, x, rng);
}
