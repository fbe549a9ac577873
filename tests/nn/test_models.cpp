#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "nn/dense.hpp"
#include "nn/models.hpp"

#include <cmath>

using namespace shm::nn;

TEST_CASE("crack net has six convolutions, a two-logit head and a freezable trunk", "[nn]") {
  shm::core::Rng rng(81);
  CrackNetConfig cfg;
  Sequential<float> net = makeCrackNet(cfg, rng);
  CHECK(net.inputShape() == Shape{3, 64, 64});
  CHECK(net.outputShape() == Shape{2, 1, 1});
  int convs = 0;
  for (int i = 0; i < net.size(); ++i) convs += net.layer(i).kind() == "conv2d";
  CHECK(convs == 6);
  const int trunk = crackNetConvLayers(cfg);
  CHECK(net.layer(trunk - 1).kind() == "flatten");
  CHECK(net.layer(trunk).kind() == "dense");
  CHECK(net.size() == trunk + 3);
  CHECK(net.layer(trunk).inShape() == Shape{32 * 2 * 2, 1, 1});
  const Mat<float> logits = net.predict(Mat<float>::Random(3 * 64 * 64, 5));
  CHECK(logits.rows() == 2);
  CHECK(logits.cols() == 5);
  CHECK(logits.allFinite());

  Sequential<float> grey = makeCrackNet(32, 1, rng);
  CHECK(grey.inputShape() == Shape{1, 32, 32});
  CHECK_THROWS_AS(makeCrackNet(16, 1, rng), shm::core::Error);
  shm::core::Rng again(81);
  CHECK(makeCrackNet(cfg, again).flatParams() == net.flatParams());
}

TEST_CASE("PPO MLP: 2x256 ReLU with orthogonal init and head gain", "[nn]") {
  shm::core::Rng rng(82);
  Sequential<double> actor = makeMlp<double>(40, {256, 256}, 5, 0.01, rng);
  CHECK(actor.size() == 5);
  CHECK(actor.outputShape() == Shape{5, 1, 1});
  CHECK(actor.layer(1).kind() == "relu");
  auto& hidden = dynamic_cast<Dense<double>&>(actor.layer(2));
  const Mat<double>& w = hidden.weight().value;
  CHECK((w * w.transpose() - 2.0 * Mat<double>::Identity(256, 256)).cwiseAbs().maxCoeff() < 1e-9);
  auto& head = dynamic_cast<Dense<double>&>(actor.layer(4));
  const Mat<double>& h = head.weight().value;
  CHECK((h * h.transpose() - 1e-4 * Mat<double>::Identity(5, 5)).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(actor.numParams() == 40 * 256 + 256 + 256 * 256 + 256 + 256 * 5 + 5);
}
