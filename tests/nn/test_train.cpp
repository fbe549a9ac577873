#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "nn/activation.hpp"
#include "nn/conv2d.hpp"
#include "nn/dense.hpp"
#include "nn/models.hpp"
#include "nn/pool.hpp"
#include "nn/train.hpp"

using namespace shm::nn;

namespace {

// 16x16 grey images of noisy concrete, centred on the mean grey as an input pipeline would; class 1
// has a dark vertical line of width 1-2 at a random column, class 0 a plain surface with the same noise.
void lines(int n, shm::core::Rng& rng, Mat<float>& x, std::vector<int>& y) {
  x.resize(256, n);
  y.resize(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    const int label = i % 2;
    const double base = rng.uniform(-0.15, 0.15);
    for (int p = 0; p < 256; ++p) x(p, i) = float(base + 0.08 * rng.normal());
    if (label) {
      const int col = int(rng.index(14)) + 1, width = 1 + int(rng.index(2));
      for (int r = 0; r < 16; ++r)
        for (int c = col; c < col + width; ++c) x(r * 16 + c, i) -= 0.35f;
    }
    y[std::size_t(i)] = label;
  }
}

Sequential<float> tinyCnn(shm::core::Rng& rng) {
  Sequential<float> net(Shape{1, 16, 16});
  net.add<Conv2d>(4, 3, 1, 1).initHe(rng);
  net.add<ReLU>();
  net.add<MaxPool2d>(2);
  net.add<Conv2d>(8, 3, 1, 1).initHe(rng);
  net.add<ReLU>();
  net.add<MaxPool2d>(2);
  net.add<Flatten>();
  net.add<Dense>(2).initHe(rng);
  return net;
}

struct Run {
  Vec<float> weights;
  std::vector<EpochStats> history;
  double accuracy;
};

Run trainTiny(std::uint64_t seed) {
  shm::core::Rng rng(seed);
  Mat<float> x;
  std::vector<int> y;
  lines(128, rng, x, y);
  Sequential<float> net = tinyCnn(rng);
  Adam<float> opt(AdamConfig{0.02});
  TrainConfig cfg;
  cfg.epochs = 10;
  cfg.batch_size = 16;
  Run r;
  r.history = train(net, opt, inMemory(x, y), cfg, rng);
  r.weights = net.flatParams();
  r.accuracy = evaluate(net, inMemory(x, y)).accuracy;
  return r;
}

}  // namespace

TEST_CASE("a small CNN learns dark lines to 100 % training accuracy in a few epochs", "[nn]") {
  for (std::uint64_t seed = 91; seed < 101; ++seed) {
    const Run r = trainTiny(seed);
    REQUIRE(r.history.size() == 10);
    CHECK(r.history.front().epoch == 1);
    CHECK(r.history.back().loss < 0.5 * r.history.front().loss);
    CHECK(r.accuracy == 1.0);
  }
}

TEST_CASE("the same seed trains to bitwise identical weights", "[nn]") {
  const Run a = trainTiny(92), b = trainTiny(92), c = trainTiny(93);
  CHECK(a.weights == b.weights);
  CHECK(a.history.back().loss == b.history.back().loss);
  CHECK(a.weights != c.weights);
}

TEST_CASE("fine-tuning with a frozen trunk trains only the head", "[nn]") {
  shm::core::Rng rng(94);
  Mat<float> x;
  std::vector<int> y;
  lines(32, rng, x, y);
  // The crack net on 32 px grey tiles; the lines are upscaled by repetition into the corner.
  Mat<float> big = Mat<float>::Zero(32 * 32, x.cols());
  for (Eigen::Index i = 0; i < x.cols(); ++i)
    for (int r = 0; r < 16; ++r)
      for (int c = 0; c < 16; ++c)
        for (int k = 0; k < 4; ++k) big((2 * r + k / 2) * 32 + 2 * c + k % 2, i) = x(r * 16 + c, i);
  CrackNetConfig cfg;
  cfg.input_px = 32;
  cfg.channels = 1;
  Sequential<float> net = makeCrackNet(cfg, rng);
  const int trunk = crackNetConvLayers(cfg);
  net.freeze(0, trunk);
  Eigen::Index trunk_params = 0;
  for (int i = 0; i < trunk; ++i)
    for (const Param<float>* p : std::as_const(net).layer(i).params()) trunk_params += p->value.size();
  const Vec<float> before = net.flatParams();
  Adam<float> opt(AdamConfig{0.01});
  TrainConfig tc;
  tc.epochs = 3;
  tc.batch_size = 8;
  tc.max_grad_norm = 1.0;
  tc.class_weights = {1.0, 2.0};
  train(net, opt, inMemory(big, y), tc, rng);
  const Vec<float> after = net.flatParams();
  CHECK(after.head(trunk_params) == before.head(trunk_params));
  CHECK(after.tail(after.size() - trunk_params) != before.tail(after.size() - trunk_params));
}

TEST_CASE("train and evaluate reject empty data and bad settings", "[nn]") {
  shm::core::Rng rng(95);
  Sequential<float> net = tinyCnn(rng);
  Adam<float> opt;
  Dataset<float> empty;
  CHECK_THROWS_AS(train(net, opt, empty, TrainConfig{}, rng), shm::core::Error);
  CHECK_THROWS_AS(evaluate(net, empty), shm::core::Error);
  Mat<float> x = Mat<float>::Zero(256, 2);
  std::vector<int> y{0, 1};
  TrainConfig bad;
  bad.batch_size = 0;
  CHECK_THROWS_AS(train(net, opt, inMemory(x, y), bad, rng), shm::core::Error);
  TrainConfig weights;
  weights.class_weights = {1.0};
  CHECK_THROWS_AS(train(net, opt, inMemory(x, y), weights, rng), shm::core::Error);
  std::vector<int> one{0};
  CHECK_THROWS_AS(inMemory(x, one), shm::core::Error);
}
