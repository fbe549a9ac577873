#include <catch2/catch.hpp>

#include "core/rng.hpp"

#include <cmath>

using shm::core::Rng;

TEST_CASE("same seed, same stream; different seed, different stream", "[core]") {
  Rng a(7), b(7), c(8);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    double x = a.uniform();
    CHECK(x == b.uniform());
    differs |= x != c.uniform();
    CHECK(x >= 0.0);
    CHECK(x < 1.0);
  }
  CHECK(differs);
}

TEST_CASE("normal draws have unit variance", "[core]") {
  Rng r(1);
  double s = 0, s2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    double x = r.normal();
    s += x;
    s2 += x * x;
  }
  CHECK(std::abs(s / n) < 0.03);
  CHECK(s2 / n == Approx(1.0).epsilon(0.03));
}
