#pragma once
// Parameter-free shape and activation layers: ReLU and Flatten.

#include "nn/layer.hpp"

namespace shm::nn {

/// max(0, x) elementwise; the gradient at exactly 0 is taken as 0.
template <class T>
class ReLU final : public Layer<T> {
public:
  explicit ReLU(Shape in) : Layer<T>(in, in) {}

  std::string kind() const override { return "relu"; }
  void forward(const Mat<T>& x, Mat<T>& y) const override { y = x.cwiseMax(T(0)); }
  void backward(const Mat<T>& /*x*/, const Mat<T>& y, const Mat<T>& dy, Mat<T>* dx, bool /*param_grads*/) override {
    if (dx) *dx = (y.array() > T(0)).select(dy, T(0));
  }
  std::unique_ptr<Layer<T>> clone() const override { return std::make_unique<ReLU>(*this); }
};

/// C x H x W to a feature vector {C*H*W, 1, 1}. The batch layout is already flat, so the data pass
/// through unchanged; the layer records the change of meaning in the architecture.
template <class T>
class Flatten final : public Layer<T> {
public:
  explicit Flatten(Shape in) : Layer<T>(in, Shape{in.size(), 1, 1}) {}

  std::string kind() const override { return "flatten"; }
  void forward(const Mat<T>& x, Mat<T>& y) const override { y = x; }
  void backward(const Mat<T>& /*x*/, const Mat<T>& /*y*/, const Mat<T>& dy, Mat<T>* dx, bool /*param_grads*/) override {
    if (dx) *dx = dy;
  }
  std::unique_ptr<Layer<T>> clone() const override { return std::make_unique<Flatten>(*this); }
};

}  // namespace shm::nn
