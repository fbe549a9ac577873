#include "nn/train.hpp"

#include "core/error.hpp"
#include "nn/loss.hpp"

#include <chrono>
#include <numeric>

namespace shm::nn {

template <class T>
Dataset<T> inMemory(const Mat<T>& x, const std::vector<int>& labels) {
  if (Eigen::Index(labels.size()) != x.cols())
    throw core::Error("nn", "dataset: " + std::to_string(x.cols()) + " samples but " + std::to_string(labels.size()) +
                                " labels");
  Dataset<T> d;
  d.size = labels.size();
  d.batch = [&x, &labels](const std::vector<std::size_t>& idx, Mat<T>& out, std::vector<int>& y) {
    out.resize(x.rows(), Eigen::Index(idx.size()));
    y.resize(idx.size());
    for (std::size_t i = 0; i < idx.size(); ++i) {
      out.col(Eigen::Index(i)) = x.col(Eigen::Index(idx[i]));
      y[i] = labels[idx[i]];
    }
  };
  return d;
}

template <class T>
std::vector<EpochStats> train(Sequential<T>& net, Adam<T>& opt, const Dataset<T>& data, const TrainConfig& cfg,
                              core::Rng& rng, const std::function<void(const EpochStats&)>& on_epoch) {
  if (data.size == 0) throw core::Error("nn", "train: the data set is empty");
  if (cfg.batch_size < 1 || cfg.epochs < 0) throw core::Error("nn", "train: batch size must be >= 1, epochs >= 0");
  std::vector<std::size_t> order(data.size);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::vector<EpochStats> history;
  Mat<T> x, dlogits;
  std::vector<int> y;
  Vec<T> weights;
  for (int epoch = 1; epoch <= cfg.epochs; ++epoch) {
    const auto start = std::chrono::steady_clock::now();
    if (cfg.shuffle)
      for (std::size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[rng.index(i + 1)]);
    double loss_sum = 0;
    std::size_t correct = 0;
    for (std::size_t b0 = 0; b0 < order.size(); b0 += std::size_t(cfg.batch_size)) {
      const std::vector<std::size_t> idx(order.begin() + std::ptrdiff_t(b0),
                                         order.begin() + std::ptrdiff_t(std::min(order.size(), b0 + cfg.batch_size)));
      data.batch(idx, x, y);
      const Vec<T>* wp = nullptr;
      if (!cfg.class_weights.empty()) {
        weights.resize(Eigen::Index(y.size()));
        for (std::size_t i = 0; i < y.size(); ++i) {
          if (y[i] < 0 || std::size_t(y[i]) >= cfg.class_weights.size())
            throw core::Error("nn", "train: label " + std::to_string(y[i]) + " has no class weight");
          weights(Eigen::Index(i)) = T(cfg.class_weights[std::size_t(y[i])]);
        }
        wp = &weights;
      }
      net.zeroGrads();
      const Mat<T>& logits = net.forward(x);
      const std::vector<int> pred = argmax(logits);
      for (std::size_t i = 0; i < y.size(); ++i) correct += pred[i] == y[i];
      loss_sum += double(softmaxCrossEntropy(logits, y, &dlogits, wp)) * double(y.size());
      net.backward(dlogits);
      const auto params = net.params();
      if (cfg.max_grad_norm > 0) clipGradNorm(params, cfg.max_grad_norm);
      opt.step(params);
    }
    EpochStats s;
    s.epoch = epoch;
    s.loss = loss_sum / double(data.size);
    s.accuracy = double(correct) / double(data.size);
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    history.push_back(s);
    if (on_epoch) on_epoch(s);
  }
  return history;
}

template <class T>
EvalStats evaluate(const Sequential<T>& net, const Dataset<T>& data, int batch_size) {
  if (data.size == 0) throw core::Error("nn", "evaluate: the data set is empty");
  if (batch_size < 1) throw core::Error("nn", "evaluate: batch size must be >= 1");
  EvalStats out;
  Mat<T> x;
  std::vector<int> y;
  std::size_t correct = 0;
  for (std::size_t b0 = 0; b0 < data.size; b0 += std::size_t(batch_size)) {
    std::vector<std::size_t> idx;
    for (std::size_t i = b0; i < std::min(data.size, b0 + std::size_t(batch_size)); ++i) idx.push_back(i);
    data.batch(idx, x, y);
    const Mat<T> logits = net.predict(x);
    const std::vector<int> pred = argmax(logits);
    for (std::size_t i = 0; i < y.size(); ++i) correct += pred[i] == y[i];
    out.loss += double(softmaxCrossEntropy<T>(logits, y, nullptr)) * double(y.size());
    out.predictions.insert(out.predictions.end(), pred.begin(), pred.end());
  }
  out.loss /= double(data.size);
  out.accuracy = double(correct) / double(data.size);
  return out;
}

template Dataset<float> inMemory<float>(const Mat<float>&, const std::vector<int>&);
template Dataset<double> inMemory<double>(const Mat<double>&, const std::vector<int>&);
template std::vector<EpochStats> train<float>(Sequential<float>&, Adam<float>&, const Dataset<float>&,
                                              const TrainConfig&, core::Rng&,
                                              const std::function<void(const EpochStats&)>&);
template std::vector<EpochStats> train<double>(Sequential<double>&, Adam<double>&, const Dataset<double>&,
                                               const TrainConfig&, core::Rng&,
                                               const std::function<void(const EpochStats&)>&);
template EvalStats evaluate<float>(const Sequential<float>&, const Dataset<float>&, int);
template EvalStats evaluate<double>(const Sequential<double>&, const Dataset<double>&, int);

}  // namespace shm::nn
