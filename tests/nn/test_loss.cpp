#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "gradcheck.hpp"
#include "nn/loss.hpp"

#include <cmath>

using namespace shm::nn;

TEST_CASE("softmax columns sum to one and survive huge logits", "[nn]") {
  Mat<double> z(3, 2);
  z << 1, 1000, 2, 1001, 3, 1002;
  const Mat<double> p = softmax(z);
  CHECK(p.col(0).sum() == Approx(1.0));
  CHECK(p.col(1).sum() == Approx(1.0));
  CHECK(p(2, 0) == Approx(std::exp(3.0) / (std::exp(1.0) + std::exp(2.0) + std::exp(3.0))));
  CHECK(p(2, 1) == Approx(p(2, 0)));
  CHECK(argmax(z) == std::vector<int>{2, 2});
}

TEST_CASE("cross-entropy value and gradient, unweighted and weighted", "[nn]") {
  shm::core::Rng rng(41);
  Mat<double> z = test::randn(4, 6, rng);
  const std::vector<int> y{0, 3, 1, 1, 2, 0};
  Vec<double> w(6);
  w << 1, 2, 0.5, 1, 3, 0.1;
  for (const Vec<double>* wp : {static_cast<const Vec<double>*>(nullptr), static_cast<const Vec<double>*>(&w)}) {
    Mat<double> dz;
    const double loss = softmaxCrossEntropy(z, y, &dz, wp);
    const Mat<double> logp = logSoftmax(z);
    double ref = 0, ws = 0;
    for (int i = 0; i < 6; ++i) {
      const double wi = wp ? w(i) : 1.0;
      ref -= wi * logp(y[std::size_t(i)], i);
      ws += wi;
    }
    CHECK(loss == Approx(ref / ws));
    auto f = [&] { return softmaxCrossEntropy<double>(z, y, nullptr, wp); };
    CHECK(test::probe(z, dz, f) < 1e-7);
  }
}

TEST_CASE("cross-entropy rejects bad labels and sizes", "[nn]") {
  Mat<double> z = Mat<double>::Zero(2, 2);
  CHECK_THROWS_AS(softmaxCrossEntropy<double>(z, {0, 2}, nullptr), shm::core::Error);
  CHECK_THROWS_AS(softmaxCrossEntropy<double>(z, {0}, nullptr), shm::core::Error);
  CHECK_THROWS_AS(softmaxCrossEntropy<double>(z, {-1, 0}, nullptr), shm::core::Error);
}
