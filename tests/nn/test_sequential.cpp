#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "gradcheck.hpp"
#include "nn/activation.hpp"
#include "nn/conv2d.hpp"
#include "nn/dense.hpp"
#include "nn/loss.hpp"
#include "nn/pool.hpp"
#include "nn/sequential.hpp"

using namespace shm::nn;

namespace {

Sequential<double> smallCnn(shm::core::Rng& rng) {
  Sequential<double> net(Shape{2, 8, 8});
  net.add<Conv2d>(3, 3, 1, 1).initHe(rng);
  net.add<ReLU>();
  net.add<MaxPool2d>(2);
  net.add<Conv2d>(4, 3, 2, 1).initHe(rng);
  net.add<ReLU>();
  net.add<Flatten>();
  net.add<Dense>(3).initHe(rng);
  return net;
}

}  // namespace

TEST_CASE("sequential chains shapes and rejects a misfit layer", "[nn]") {
  shm::core::Rng rng(61);
  Sequential<double> net = smallCnn(rng);
  CHECK(net.size() == 7);
  CHECK(net.outputShape() == Shape{3, 1, 1});
  CHECK(net.layer(3).outShape() == Shape{4, 2, 2});
  CHECK_THROWS_AS(net.push(std::make_unique<Dense<double>>(Shape{5, 1, 1}, 2)), shm::core::Error);
  CHECK(net.describe().find("conv2d 4 3 2 1") != std::string::npos);
}

TEST_CASE("whole-network cross-entropy gradient matches finite differences", "[nn]") {
  shm::core::Rng rng(62);
  Sequential<double> net = smallCnn(rng);
  Mat<double> x = test::randn(128, 5, rng);
  const std::vector<int> y{0, 1, 2, 1, 0};
  net.zeroGrads();
  Mat<double> dlogits, dx;
  softmaxCrossEntropy(net.forward(x), y, &dlogits);
  net.backward(dlogits, &dx);
  // Parameters are probed through the flat view, which also checks its ordering matches flatGrads().
  Mat<double> p = net.flatParams();
  const Mat<double> g = net.flatGrads();
  auto lossP = [&] {
    net.setFlatParams(p.col(0));
    return softmaxCrossEntropy<double>(net.predict(x), y, nullptr);
  };
  CHECK(test::probe(p, g, lossP) < 1e-6);
  net.setFlatParams(p.col(0));
  auto lossX = [&] { return softmaxCrossEntropy<double>(net.predict(x), y, nullptr); };
  CHECK(test::probe(x, dx, lossX) < 1e-6);
}

TEST_CASE("gradients accumulate until zeroGrads and frozen layers get none", "[nn]") {
  shm::core::Rng rng(63);
  Sequential<double> net = smallCnn(rng);
  const Mat<double> x = test::randn(128, 2, rng);
  const Mat<double> dy = test::randn(3, 2, rng);
  net.zeroGrads();
  net.forward(x);
  net.backward(dy);
  const Vec<double> once = net.flatGrads();
  net.backward(dy);
  CHECK((net.flatGrads() - 2 * once).cwiseAbs().maxCoeff() < 1e-12);

  net.zeroGrads();
  net.freeze(0, 5);
  CHECK(net.frozen(0));
  CHECK_FALSE(net.frozen(6));
  net.forward(x);
  net.backward(dy);
  const Vec<double> g = net.flatGrads();
  const Eigen::Index conv_params = 3 * 2 * 9 + 3 + 4 * 3 * 9 + 4;
  CHECK(g.head(conv_params).isZero());
  CHECK((g.tail(g.size() - conv_params) - once.tail(g.size() - conv_params)).cwiseAbs().maxCoeff() < 1e-12);
  int frozen = 0;
  for (const ParamRef<double>& r : net.params()) frozen += r.frozen;
  CHECK(frozen == 4);
  CHECK_THROWS_AS(net.freeze(3, 9), shm::core::Error);

  net.setLearningRateScale(5, net.size(), 0.1);
  for (std::size_t i = 0; const ParamRef<double>& r : net.params()) CHECK(r.lr_scale == (i++ < 4 ? 1.0 : 0.1));
  CHECK(Sequential<double>(net).params().back().lr_scale == 0.1);  // copies keep the factors
  CHECK_THROWS_AS(net.setLearningRateScale(0, 99, 0.5), shm::core::Error);
  CHECK_THROWS_AS(net.setLearningRateScale(0, 1, -1.0), shm::core::Error);
}

TEST_CASE("flat parameter round trip, deep copies and layer transfer", "[nn]") {
  shm::core::Rng rng(64);
  Sequential<double> a = smallCnn(rng), b = smallCnn(rng);
  CHECK(a.flatParams() != b.flatParams());
  CHECK(a.numParams() == a.flatParams().size());
  Sequential<double> c = a;
  CHECK(c.flatParams() == a.flatParams());
  c.setFlatParams(Vec<double>::Zero(c.numParams()));
  CHECK(a.flatParams() != c.flatParams());  // a deep copy, not shared layers
  CHECK_THROWS_AS(c.setFlatParams(Vec<double>::Zero(3)), shm::core::Error);

  b.copyLayersFrom(a, 0, 5);
  const Eigen::Index conv_params = 3 * 2 * 9 + 3 + 4 * 3 * 9 + 4;
  CHECK(b.flatParams().head(conv_params) == a.flatParams().head(conv_params));
  CHECK(b.flatParams().tail(20) != a.flatParams().tail(20));  // the dense head stays its own
  Sequential<double> other(Shape{2, 8, 8});
  other.add<Conv2d>(5, 3, 1, 1);
  CHECK_THROWS_AS(b.copyLayersFrom(other, 0, 1), shm::core::Error);
  const Mat<double> x = test::randn(128, 3, rng);
  CHECK((a.predict(x) - a.forward(x)).cwiseAbs().maxCoeff() == 0);
}
