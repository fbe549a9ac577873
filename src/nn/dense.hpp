#pragma once
// Fully connected layer y = W x + b, W of shape (out, in). Any input shape is accepted and read as
// its flat C*H*W vector, so a Dense can follow a conv stack directly (Flatten only documents it).

#include "core/rng.hpp"
#include "nn/layer.hpp"

namespace shm::nn {

template <class T>
class Dense final : public Layer<T> {
public:
  /// Zero-initialised layer from `in` (flattened) to `out` features; call an init function next.
  Dense(Shape in, int out);

  std::string kind() const override { return "dense"; }
  std::vector<std::int64_t> config() const override { return {this->outShape().c}; }
  void forward(const Mat<T>& x, Mat<T>& y) const override;
  void backward(const Mat<T>& x, const Mat<T>& y, const Mat<T>& dy, Mat<T>* dx, bool param_grads) override;
  std::vector<Param<T>*> params() override { return {&w_, &b_}; }
  std::unique_ptr<Layer<T>> clone() const override { return std::make_unique<Dense>(*this); }

  /// He-normal weights, zero bias (hidden layers in front of a ReLU).
  void initHe(core::Rng& rng);
  /// Orthogonal weights times `gain`, zero bias (PPO: sqrt 2 hidden, 0.01 policy head, 1 value head).
  void initOrthogonal(double gain, core::Rng& rng);

  /// Weights (out x in) and bias (out x 1).
  Param<T>& weight() { return w_; }
  Param<T>& bias() { return b_; }

private:
  Param<T> w_, b_;
};

}  // namespace shm::nn
