#pragma once
// A minibatch training loop for classifiers (the crack CNN's pre-training and fine-tuning) and its
// evaluation. Data come through a batch callback so a caller can decode images lazily instead of
// holding 32,000 patches as floats.

#include "core/rng.hpp"
#include "nn/adam.hpp"
#include "nn/sequential.hpp"

#include <cstddef>
#include <functional>
#include <vector>

namespace shm::nn {

/// A labelled data set: its size and a function that fills x (one column per index, the network's
/// input layout) and the labels for a list of sample indices.
template <class T>
struct Dataset {
  std::size_t size = 0;
  std::function<void(const std::vector<std::size_t>& indices, Mat<T>& x, std::vector<int>& labels)> batch;
};

/// A Dataset over columns of an in-memory matrix; x and labels must outlive it.
template <class T>
Dataset<T> inMemory(const Mat<T>& x, const std::vector<int>& labels);

struct TrainConfig {
  int epochs = 10;
  int batch_size = 64;
  bool shuffle = true;               // reshuffle every epoch from the Rng
  double max_grad_norm = 0;          // global clip; 0 = off
  std::vector<double> class_weights; // per-class loss weights (empty = all 1)
};

struct EpochStats {
  int epoch = 0;          // 1-based
  double loss = 0;        // mean training loss over the epoch's minibatches (before each update)
  double accuracy = 0;    // fraction of training samples classified right during the epoch
  double seconds = 0;
};

/// Trains `net` (unfrozen layers only) with `opt` on softmax cross-entropy; returns one entry per
/// epoch and calls `on_epoch` after each (for progress and logs). Deterministic for a given Rng.
template <class T>
std::vector<EpochStats> train(Sequential<T>& net, Adam<T>& opt, const Dataset<T>& data, const TrainConfig& cfg,
                              core::Rng& rng, const std::function<void(const EpochStats&)>& on_epoch = {});

struct EvalStats {
  double loss = 0;
  double accuracy = 0;
  std::vector<int> predictions;  // argmax class per sample, in data order
};

/// Mean loss, accuracy and predictions of `net` on `data`, in batches of `batch_size`.
template <class T>
EvalStats evaluate(const Sequential<T>& net, const Dataset<T>& data, int batch_size = 256);

}  // namespace shm::nn
