#include "detect/train_cnn.hpp"

#include "core/error.hpp"
#include "core/progress.hpp"
#include "detect/cnn.hpp"
#include "nn/adam.hpp"
#include "nn/models.hpp"
#include "nn/param_file.hpp"

#include <algorithm>
#include <cmath>

namespace shm::detect {

TileSet loadTiles(const std::vector<Sample>& samples, int tile_px, bool quiet) {
  TileSet t;
  t.tile_px = tile_px;
  const size_t n = size_t(tile_px) * tile_px;
  t.pixels.resize(samples.size() * n);
  core::Progress progress("decode", double(samples.size()), quiet);
  for (size_t i = 0; i < samples.size(); ++i) {
    const deck::Image rgb = loadSample(samples[i].path, tile_px);
    for (size_t k = 0; k < n; ++k)  // ITU-R BT.601 luma, as OpenCV's RGB -> grey
      t.pixels[i * n + k] = std::uint8_t((299 * rgb.data[3 * k] + 587 * rgb.data[3 * k + 1] + 114 * rgb.data[3 * k + 2] + 500) / 1000);
    t.labels.push_back(samples[i].crack ? 1 : 0);
    if ((i + 1) % 500 == 0) progress.update(double(i + 1));
  }
  progress.finish();
  return t;
}

nn::Dataset<float> tileDataset(const TileSet& tiles, core::Rng* augment) {
  nn::Dataset<float> d;
  d.size = tiles.size();
  d.batch = [&tiles, augment](const std::vector<std::size_t>& idx, nn::Mat<float>& x, std::vector<int>& labels) {
    const int s = tiles.tile_px;
    x.resize(s * s, Eigen::Index(idx.size()));
    labels.resize(idx.size());
    deck::Image tile(s, s, 1);
    for (size_t b = 0; b < idx.size(); ++b) {
      const std::uint8_t* src = &tiles.pixels[idx[b] * size_t(s) * s];
      const int sym = augment ? int(augment->index(8)) : 0;
      for (int r = 0; r < s; ++r)
        for (int c = 0; c < s; ++c) {
          int rr = sym & 1 ? s - 1 - r : r, cc = sym & 2 ? s - 1 - c : c;
          if (sym & 4) std::swap(rr, cc);
          tile.at(r, c) = src[rr * s + cc];
        }
      tileInput(tile, x.col(Eigen::Index(b)).data());
      labels[b] = tiles.labels[idx[b]];
    }
  };
  return d;
}

nn::Sequential<float> trainCrackNet(const TileSet& train, const CnnTrainOptions& o,
                                    const std::function<void(const nn::EpochStats&)>& on_epoch) {
  core::Rng rng(o.seed);
  const nn::CrackNetConfig cfg = crackNetConfig(o.tile_px);
  nn::Sequential<float> net = nn::makeCrackNet(cfg, rng);
  if (!o.init.empty()) {
    core::Rng unused(0);
    nn::Sequential<float> pre = nn::makeCrackNet(cfg, unused);
    nn::loadParams(o.init, pre);
    const int trunk = nn::crackNetConvLayers(cfg);
    if (o.freeze_conv) {
      net.copyLayersFrom(pre, 0, trunk);  // pre-trained convolutions under the fresh head
      int frozen = trunk;
      if (o.train_last_conv)
        for (int i = 0; i < trunk; ++i)
          if (net.layer(i).kind() == "conv2d") frozen = i;  // the last block: its conv, ReLU and pool
      net.freeze(0, frozen);
      net.setLearningRateScale(frozen, trunk, o.last_conv_lr_scale);
    } else {
      net = std::move(pre);
    }
  }
  nn::AdamConfig ac;
  ac.lr = o.learning_rate;
  nn::Adam<float> opt(ac);
  nn::TrainConfig tc;
  tc.epochs = o.epochs;
  tc.batch_size = o.batch_size;
  core::Rng augment = rng.split();
  const nn::Dataset<float> data = tileDataset(train, &augment);
  // Cosine learning-rate decay, one nn::train call per epoch: the last epochs settle the weights
  // that a constant rate keeps shaking.
  tc.epochs = 1;
  for (int e = 0; e < o.epochs; ++e) {
    opt.setLearningRate(o.learning_rate * 0.5 * (1.0 + std::cos(M_PI * e / o.epochs)));
    nn::train(net, opt, data, tc, rng, [&](const nn::EpochStats& s) {
      nn::EpochStats numbered = s;
      numbered.epoch = e + 1;
      if (on_epoch) on_epoch(numbered);
    });
  }
  return net;
}

TileSet concat(const TileSet& a, const TileSet& b) {
  if (a.size() > 0 && b.size() > 0 && a.tile_px != b.tile_px)
    throw core::Error("dataset", "cannot mix tiles of " + std::to_string(a.tile_px) + " and " + std::to_string(b.tile_px) + " px");
  TileSet t = a;
  if (t.size() == 0) t.tile_px = b.tile_px;
  t.pixels.insert(t.pixels.end(), b.pixels.begin(), b.pixels.end());
  t.labels.insert(t.labels.end(), b.labels.begin(), b.labels.end());
  return t;
}

double tileAccuracy(const nn::Sequential<float>& net, const TileSet& tiles) {
  if (tiles.size() == 0) return 0.0;
  return nn::evaluate(net, tileDataset(tiles, nullptr)).accuracy;
}

Evaluation tileEvaluation(const nn::Sequential<float>& net, const TileSet& tiles) {
  int tp = 0, fp = 0, tn = 0, fn = 0;
  if (tiles.size() > 0) {
    const std::vector<int> said = nn::evaluate(net, tileDataset(tiles, nullptr)).predictions;
    for (size_t i = 0; i < tiles.size(); ++i)
      if (tiles.labels[i] == 1) (said[i] == 1 ? tp : fn)++;
      else (said[i] == 1 ? fp : tn)++;
  }
  return scores(tp, fp, tn, fn, 0.0);
}

}  // namespace shm::detect
