#pragma once
// A chain of layers with forward/backward over batches, parameter access as one flat vector (for
// MPI all-reduce of gradients and broadcast of weights), and freezing of layer ranges for transfer
// learning. The container keeps every layer's activations from the last forward() for backward().

#include "nn/layer.hpp"

#include <memory>
#include <vector>

namespace shm::nn {

template <class T>
class Sequential {
public:
  /// An empty network taking samples of shape `input`.
  explicit Sequential(Shape input) : input_(input) {}
  Sequential(const Sequential& other);
  Sequential& operator=(const Sequential& other);
  Sequential(Sequential&&) noexcept = default;
  Sequential& operator=(Sequential&&) noexcept = default;

  /// Appends a layer built on the current output shape, e.g. add<Conv2d>(16, 3, 1, 1); returns it.
  template <template <class> class L, class... A>
  L<T>& add(A&&... args) {
    auto layer = std::make_unique<L<T>>(outputShape(), std::forward<A>(args)...);
    L<T>& ref = *layer;
    push(std::move(layer));
    return ref;
  }
  /// Appends a ready-made layer; throws core::Error("nn") if its input shape does not fit.
  void push(std::unique_ptr<Layer<T>> layer);

  int size() const { return int(layers_.size()); }
  Layer<T>& layer(int i) { return *layers_.at(std::size_t(i)); }
  const Layer<T>& layer(int i) const { return *layers_.at(std::size_t(i)); }
  Shape inputShape() const { return input_; }
  Shape outputShape() const { return layers_.empty() ? input_ : layers_.back()->outShape(); }

  /// Runs the batch through all layers, keeping the activations for backward(); returns the output.
  const Mat<T>& forward(const Mat<T>& x);
  /// Inference only: the same output without touching the stored activations.
  Mat<T> predict(const Mat<T>& x) const;
  /// Back-propagates dL/doutput of the last forward(): adds parameter gradients of unfrozen layers
  /// and, when dx is not null, writes dL/dinput. Layers below the lowest trainable one are skipped.
  void backward(const Mat<T>& dy, Mat<T>* dx = nullptr);
  /// Sets every gradient to zero (gradients accumulate over backward() calls).
  void zeroGrads();

  /// All trainable tensors in layer order, each flagged with its layer's frozen state.
  std::vector<ParamRef<T>> params();
  /// Total number of parameters (frozen ones included).
  Eigen::Index numParams() const;
  /// All parameters concatenated in params() order, each tensor column-major.
  Vec<T> flatParams() const;
  /// All gradients in the same order as flatParams().
  Vec<T> flatGrads() const;
  /// Inverse of flatParams(); throws core::Error("nn") on a size mismatch.
  void setFlatParams(const Vec<T>& flat);
  /// Inverse of flatGrads() (e.g. after an all-reduce); throws core::Error("nn") on a size mismatch.
  void setFlatGrads(const Vec<T>& flat);

  /// Freezes (or with false unfreezes) layers [first, last): their parameters get no gradients and
  /// optimisers leave them alone.
  void freeze(int first, int last, bool frozen = true);
  bool frozen(int i) const { return frozen_.at(std::size_t(i)); }
  /// Sets the learning-rate factor of layers [first, last) (default 1), which params() hands to the
  /// optimiser: discriminative fine-tuning lets a pre-trained block adapt without forgetting.
  void setLearningRateScale(int first, int last, double scale);
  /// Copies the parameters of layers [first, last) from `other`, whose layers there must have the same
  /// kinds, shapes and configs (transfer learning: pre-trained convs under a fresh head).
  void copyLayersFrom(const Sequential& other, int first, int last);

  /// One line per layer: index, kind, config, in -> out shape, parameter count, frozen mark.
  std::string describe() const;

private:
  Shape input_;
  std::vector<std::unique_ptr<Layer<T>>> layers_;
  std::vector<bool> frozen_;
  std::vector<double> lr_scale_;
  std::vector<Mat<T>> acts_;
  Mat<T> grad_, next_;  // backward's gradient buffers, kept to reuse their memory
};

}  // namespace shm::nn
