#include <catch2/catch.hpp>

#include "nn/init.hpp"

#include <cmath>

using namespace shm::nn;

TEST_CASE("he normal has variance 2 / fan_in and is reproducible", "[nn]") {
  shm::core::Rng a(51), b(51);
  Mat<float> w(200, 100), v(200, 100);
  heNormal(w, 50, a);
  heNormal(v, 50, b);
  CHECK(w == v);
  const double var = w.cast<double>().array().square().mean();
  CHECK(var == Approx(2.0 / 50).epsilon(0.03));
}

TEST_CASE("orthogonal init is orthonormal times gain for tall and wide matrices", "[nn]") {
  shm::core::Rng rng(52);
  Mat<double> tall(40, 10), wide(10, 40);
  orthogonal(tall, std::sqrt(2.0), rng);
  orthogonal(wide, 0.5, rng);
  CHECK((tall.transpose() * tall - 2.0 * Mat<double>::Identity(10, 10)).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((wide * wide.transpose() - 0.25 * Mat<double>::Identity(10, 10)).cwiseAbs().maxCoeff() < 1e-12);
  // Square: a rotation or reflection, so every column has norm exactly gain and the map keeps lengths.
  Mat<double> sq(16, 16);
  orthogonal(sq, 1.0, rng);
  CHECK((sq * sq.transpose() - Mat<double>::Identity(16, 16)).cwiseAbs().maxCoeff() < 1e-12);
}
