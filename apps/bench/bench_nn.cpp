// nn benchmarks, single core: Eigen's float GEMM rate as the yardstick, the crack CNN's forward time
// per 512 x 512 frame (64 tiles of 64 x 64; target <= 10 ms, issue 4), one mid-sized convolution's
// rate next to GEMM, the CNN's training throughput, and the PPO MLP's forward + backward throughput
// on a 768-sample minibatch (issue 6 wants the PPO update at >= 50 % of the GEMM rate).
// Each time is the best of several repetitions: on a shared machine the minimum is the figure that
// reflects the code rather than the neighbours.

#include "bench.hpp"

#include "nn/adam.hpp"
#include "nn/conv2d.hpp"
#include "nn/loss.hpp"
#include "nn/models.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <string>

namespace {

using namespace shm;
using bench::bestOf;
using bench::gemmGflops;
using Clock = std::chrono::steady_clock;

// Multiply-adds x 2 of every convolution and dense layer for one sample.
double flopsPerSample(const nn::Sequential<float>& net) {
  double f = 0;
  for (int i = 0; i < net.size(); ++i) {
    const nn::Layer<float>& l = net.layer(i);
    if (l.kind() == "conv2d" || l.kind() == "dense") {
      const nn::Param<float>& w = *l.params()[0];
      f += 2.0 * double(w.value.size()) * (l.kind() == "conv2d" ? l.outShape().h * l.outShape().w : 1);
    }
  }
  return f;
}

std::string ratioTo(double gflops, double gemm) {
  return "\"fraction_of_gemm\":" + std::to_string(gflops / gemm);
}

bench::Register gemm("nn_gemm", [](bench::Report& rep) {
  rep.figure("nn_gemm_512_float", gemmGflops(), "GFLOP/s", "\"threads\":1");
});

bench::Register cracknet("nn_cracknet_frame", [](bench::Report& rep) {
  const double g = gemmGflops();
  for (int channels : {3, 1}) {
    core::Rng rng(1);
    const nn::Sequential<float> net = nn::makeCrackNet(64, channels, rng);
    const nn::Mat<float> tiles = nn::Mat<float>::Random(channels * 64 * 64, 64);  // one 512 x 512 frame
    nn::Mat<float> out;
    const double t = bestOf(20, [&] { out = net.predict(tiles); });
    const double gf = flopsPerSample(net) * 64 / t / 1e9;
    const std::string tag = channels == 3 ? "rgb" : "grey";
    rep.figure("nn_cracknet_" + tag + "_ms_per_512_frame", t * 1e3, "ms",
               "\"tiles\":64,\"tile_px\":64,\"target_ms\":10,\"gflops\":" + std::to_string(gf) + "," + ratioTo(gf, g));
  }
});

bench::Register conv("nn_conv_layer", [](bench::Report& rep) {
  const double g = gemmGflops();
  core::Rng rng(2);
  nn::Conv2d<float> layer(nn::Shape{16, 32, 32}, 32, 3, 1, 1);
  layer.initHe(rng);
  const nn::Mat<float> x = nn::Mat<float>::Random(16 * 32 * 32, 64);
  nn::Mat<float> y;
  const double t = bestOf(10, [&] { layer.forward(x, y); });
  const double gf = 2.0 * double(layer.weight().value.size()) * 32 * 32 * 64 / t / 1e9;
  rep.figure("nn_conv3x3_16to32_32px_forward", gf, "GFLOP/s", "\"batch\":64," + ratioTo(gf, g));
});

bench::Register cracktrain("nn_cracknet_train", [](bench::Report& rep) {
  core::Rng rng(3);
  nn::Sequential<float> net = nn::makeCrackNet(64, 3, rng);
  nn::Adam<float> opt;
  const nn::Mat<float> x = nn::Mat<float>::Random(3 * 64 * 64, 64);
  std::vector<int> y(64);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = int(i % 2);
  nn::Mat<float> dlogits;
  const double t = bestOf(5, [&] {
    net.zeroGrads();
    nn::softmaxCrossEntropy(net.forward(x), y, &dlogits);
    net.backward(dlogits);
    opt.step(net.params());
  });
  rep.figure("nn_cracknet_rgb_train_images_per_s", 64 / t, "images/s", "\"batch\":64,\"tile_px\":64");
});

bench::Register mlp("nn_mlp", [](bench::Report& rep) {
  const double g = gemmGflops();
  core::Rng rng(4);
  const int obs = 128, actions = 5, batch = 768;
  nn::Sequential<float> net = nn::makeMlp<float>(obs, {256, 256}, actions, 0.01, rng);
  const nn::Mat<float> x = nn::Mat<float>::Random(obs, batch), dy = nn::Mat<float>::Random(actions, batch);
  const double t = bestOf(20, [&] {
    net.zeroGrads();
    net.forward(x);
    net.backward(dy);
  });
  // Forward one product per layer, backward two (weights and inputs) except the first layer, whose
  // input gradient nobody needs and the network skips.
  const double macs = double(obs) * 256 + 256.0 * 256 + 256.0 * actions;
  const double gf = 2.0 * (3 * macs - double(obs) * 256) * batch / t / 1e9;
  rep.figure("nn_mlp_2x256_fwd_bwd_samples_per_s", batch / t, "samples/s",
             "\"batch\":768,\"obs\":128,\"gflops\":" + std::to_string(gf) + "," + ratioTo(gf, g));
});

}  // namespace
