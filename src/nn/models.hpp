#pragma once
// Architecture factories: the crack-detector CNN (issue 4) and the PPO actor/critic MLP (issue 6).

#include "core/rng.hpp"
#include "nn/sequential.hpp"

#include <array>
#include <vector>

namespace shm::nn {

/// The crack CNN's sizes. The defaults were picked by measurement (apps/bench/bench_nn.cpp,
/// "nn_cracknet_frame"): six 3x3 convolutions 16-8-16-16-32-32, the first with stride 2, max-pool
/// after convolutions 1, 3, 5 and 6, so a 512 x 512 frame cut into 64 tiles of 64 x 64 runs in under
/// 10 ms on one core. The first convolution is the widest because it alone sees the tile at full
/// resolution, where a close-up's hair-line crack is a fraction of a pixel wide: with 8 maps the net
/// stalled at 99.25 % training accuracy however much data it had. The paper's wider 6-conv nets cost
/// 4-8x more.
struct CrackNetConfig {
  int input_px = 64;                            // square tile side; at least 32
  int channels = 3;                             // 1 grey, 3 RGB
  std::array<int, 6> widths{16, 8, 16, 16, 32, 32};
  std::array<bool, 6> pool_after{true, false, true, false, true, true};
  int first_stride = 2;
  int hidden = 64;                              // classifier head: dense(hidden) -> relu -> dense(2)
};

/// Builds and He-initialises the crack CNN: six conv + ReLU blocks, then Flatten, Dense(hidden),
/// ReLU, Dense(2) logits (0 = no crack, 1 = crack). The head is the last three layers, so
/// `net.freeze(0, crackNetConvLayers(cfg))` freezes the convolutional trunk for fine-tuning.
/// Throws core::Error("nn") if the tile is too small for the pooling.
Sequential<float> makeCrackNet(const CrackNetConfig& cfg, core::Rng& rng);

/// makeCrackNet with the default sizes for the given tile side and channel count.
inline Sequential<float> makeCrackNet(int input_px, int channels, core::Rng& rng) {
  CrackNetConfig cfg;
  cfg.input_px = input_px;
  cfg.channels = channels;
  return makeCrackNet(cfg, rng);
}

/// Number of layers before the classifier head (the trunk to freeze or copy in transfer learning).
int crackNetConvLayers(const CrackNetConfig& cfg);

/// A ReLU MLP in -> hidden... -> out with orthogonal init: gain sqrt 2 on hidden layers and
/// `head_gain` on the output layer (PPO: 0.01 for the policy logits, 1 for the value), zero biases.
template <class T>
Sequential<T> makeMlp(int in, const std::vector<int>& hidden, int out, double head_gain, core::Rng& rng);

}  // namespace shm::nn
