#pragma once
// Training the crack net on an image set in the public layout: pre-training from scratch on
// close-ups, and the paper's transfer step, fine-tuning on simulator tiles with the pre-trained
// convolutions frozen under a fresh classifier head. Images are decoded once into grey tiles of
// the net's input size (4 KB each at 64 px) and augmented per batch by the eight flips and
// quarter turns, which leave "crack or not" unchanged.

#include "detect/dataset.hpp"
#include "detect/evaluate.hpp"
#include "nn/sequential.hpp"
#include "nn/train.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace shm::detect {

/// Epochs of a fine-tune from --init when none are given: on about 500 labelled 128 px photo
/// patches, training the whole net at the default rate for 20 epochs measured best held-out
/// (8 stopped short, 30 at a third of the rate no better), in well under a minute on 2 cores.
inline constexpr int kFineTuneEpochs = 20;

struct CnnTrainOptions {
  int tile_px = 64;           ///< net input side, pixels (config detect.cnn.tile_px)
  int epochs = 8;
  int batch_size = 64;
  double learning_rate = 3e-3;///< Adam, peak of a cosine decay over the epochs (project choice; the paper gives none)
  std::string init;           ///< weights to start from; empty = He-initialised from the seed
  bool freeze_conv = false;   ///< with init: keep its convolutions, train a fresh head only
  bool train_last_conv = false;///< with freeze_conv: the last convolution block trains too (the issue's option)
  double last_conv_lr_scale = 1.0;///< with train_last_conv: that block's learning rate relative to the head's
  std::uint64_t seed = 1;
};

/// Samples decoded to grey tiles of side tile_px with their labels (0 no crack, 1 crack).
struct TileSet {
  int tile_px = 0;
  std::vector<std::uint8_t> pixels;  ///< size() * tile_px^2 bytes
  std::vector<int> labels;
  std::size_t size() const { return labels.size(); }
};

/// Decodes the samples (core::Error("dataset") naming a file that cannot be read).
TileSet loadTiles(const std::vector<Sample>& samples, int tile_px, bool quiet = true);

/// An nn::Dataset over the tiles; with `augment`, each batch applies one of the eight
/// symmetries per sample, drawn from `rng` (which must outlive the dataset).
nn::Dataset<float> tileDataset(const TileSet& tiles, core::Rng* augment);

/// Trains the crack net on `train` and returns it; `on_epoch` sees each epoch's statistics.
/// With options.init the file's net is loaded (core::Error("model") naming it when bad); with
/// freeze_conv its trunk is copied under a new head and frozen (all but the last convolution block
/// with train_last_conv, which then learns at last_conv_lr_scale times the head's rate).
nn::Sequential<float> trainCrackNet(const TileSet& train, const CnnTrainOptions& options,
                                    const std::function<void(const nn::EpochStats&)>& on_epoch = {});

/// The samples of both sets, `a`'s first (a mixed training set: close-ups and simulator tiles).
TileSet concat(const TileSet& a, const TileSet& b);

/// Accuracy of the net on tiles (no augmentation), in [0, 1].
double tileAccuracy(const nn::Sequential<float>& net, const TileSet& tiles);

/// The net's scores on tiles (no augmentation; crack when its logit wins, as the close-up
/// threshold 0.5 decides), per class from the confusion counts; ms_per_image is 0.
Evaluation tileEvaluation(const nn::Sequential<float>& net, const TileSet& tiles);

}  // namespace shm::detect
