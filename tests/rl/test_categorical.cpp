#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "rl/categorical.hpp"

#include <cmath>

using namespace shm::rl;

TEST_CASE("masked log-softmax normalises over valid actions only and gives -inf elsewhere", "[rl]") {
  shm::nn::Mat<double> z(3, 2);
  z << 1, 0, 2, 5, 3, 0;
  MaskMatrix m(3, 2);
  m << true, true, false, false, true, true;
  const auto lp = maskedLogSoftmax<double>(z, m);
  const double lse0 = std::log(std::exp(1.0) + std::exp(3.0));
  CHECK(lp(0, 0) == Approx(1 - lse0));
  CHECK(lp(2, 0) == Approx(3 - lse0));
  CHECK(std::isinf(lp(1, 0)));
  CHECK(lp(0, 1) == Approx(-std::log(2.0)));  // column 1: two valid actions with equal logits
  CHECK(std::isinf(lp(1, 1)));
  const auto h = maskedEntropy<double>(lp, m);
  CHECK(h[1] == Approx(std::log(2.0)));
  const double p = std::exp(1 - lse0);
  CHECK(h[0] == Approx(-(p * std::log(p) + (1 - p) * std::log(1 - p))));
}

TEST_CASE("masked log-softmax rejects a sample without valid actions and shape mismatches", "[rl]") {
  shm::nn::Mat<float> z = shm::nn::Mat<float>::Zero(2, 1);
  MaskMatrix none = MaskMatrix::Constant(2, 1, false);
  CHECK_THROWS_AS(maskedLogSoftmax<float>(z, none), shm::core::Error);
  CHECK_THROWS_AS(maskedLogSoftmax<float>(z, MaskMatrix::Constant(3, 1, true)), shm::core::Error);
}
