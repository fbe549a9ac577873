#include <catch2/catch.hpp>

#include "gradcheck.hpp"
#include "nn/dense.hpp"

using namespace shm::nn;

TEST_CASE("dense computes W x + b per column", "[nn]") {
  Dense<double> d(Shape{3, 1, 1}, 2);
  d.weight().value << 1, 2, 3, -1, 0, 1;
  d.bias().value << 0.5, -0.5;
  Mat<double> x(3, 2), y;
  x << 1, 0, 1, 1, 1, 2;
  d.forward(x, y);
  CHECK(y(0, 0) == Approx(6.5));
  CHECK(y(1, 0) == Approx(-0.5));
  CHECK(y(0, 1) == Approx(8.5));
  CHECK(y(1, 1) == Approx(1.5));
}

TEST_CASE("dense gradients match finite differences", "[nn]") {
  shm::core::Rng rng(3);
  Dense<double> d(Shape{2, 3, 2}, 5);  // image-shaped input is read flat
  d.initHe(rng);
  d.bias().value = test::randn(5, 1, rng);
  test::checkLayer(d, test::randn(12, 4, rng), rng);
}

TEST_CASE("dense orthogonal init gives orthonormal rows times gain", "[nn]") {
  shm::core::Rng rng(5);
  Dense<double> d(Shape{64, 1, 1}, 8);
  d.initOrthogonal(0.01, rng);
  const Mat<double> wwt = d.weight().value * d.weight().value.transpose();
  CHECK((wwt - 1e-4 * Mat<double>::Identity(8, 8)).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(d.bias().value.isZero());
}
