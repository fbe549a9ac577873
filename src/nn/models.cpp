#include "nn/models.hpp"

#include "core/error.hpp"
#include "nn/activation.hpp"
#include "nn/conv2d.hpp"
#include "nn/dense.hpp"
#include "nn/pool.hpp"

#include <cmath>

namespace shm::nn {

Sequential<float> makeCrackNet(const CrackNetConfig& cfg, core::Rng& rng) {
  if (cfg.channels < 1 || cfg.hidden < 1 || cfg.input_px < 1)
    throw core::Error("nn", "crack net: channels and hidden width must be >= 1");
  Sequential<float> net(Shape{cfg.channels, cfg.input_px, cfg.input_px});
  try {
    for (int i = 0; i < 6; ++i) {
      net.add<Conv2d>(cfg.widths[std::size_t(i)], 3, i == 0 ? cfg.first_stride : 1, 1).initHe(rng);
      net.add<ReLU>();
      if (cfg.pool_after[std::size_t(i)]) net.add<MaxPool2d>(2);
    }
  } catch (const core::Error& e) {
    // The layer's own message names the misfit; say which net and tile caused it.
    throw core::Error("nn", "crack net: a " + std::to_string(cfg.input_px) + " px tile is too small (" + e.what() + ")");
  }
  net.add<Flatten>();
  net.add<Dense>(cfg.hidden).initHe(rng);
  net.add<ReLU>();
  net.add<Dense>(2).initHe(rng);
  return net;
}

int crackNetConvLayers(const CrackNetConfig& cfg) {
  int n = 0;
  for (bool p : cfg.pool_after) n += p ? 3 : 2;
  return n + 1;  // the Flatten belongs to the trunk: it has no parameters
}

template <class T>
Sequential<T> makeMlp(int in, const std::vector<int>& hidden, int out, double head_gain, core::Rng& rng) {
  Sequential<T> net(Shape{in, 1, 1});
  for (int h : hidden) {
    net.template add<Dense>(h).initOrthogonal(std::sqrt(2.0), rng);
    net.template add<ReLU>();
  }
  net.template add<Dense>(out).initOrthogonal(head_gain, rng);
  return net;
}

template Sequential<float> makeMlp<float>(int, const std::vector<int>&, int, double, core::Rng&);
template Sequential<double> makeMlp<double>(int, const std::vector<int>&, int, double, core::Rng&);

}  // namespace shm::nn
