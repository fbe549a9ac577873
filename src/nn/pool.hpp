#pragma once
// Spatial pooling: max-pool with a square window (floor output size, no padding) and global average
// pooling (one value per channel, for fully convolutional heads of any input size).

#include "nn/layer.hpp"

namespace shm::nn {

template <class T>
class MaxPool2d final : public Layer<T> {
public:
  /// Window `kernel` x `kernel` moved by `stride` (defaults to the window size, i.e. non-overlapping).
  /// Throws core::Error("nn") when the window does not fit the input.
  MaxPool2d(Shape in, int kernel, int stride = 0);

  std::string kind() const override { return "maxpool2d"; }
  std::vector<std::int64_t> config() const override { return {kernel_, stride_}; }
  void forward(const Mat<T>& x, Mat<T>& y) const override;
  /// Routes each output's gradient to the first input attaining the window maximum.
  void backward(const Mat<T>& x, const Mat<T>& y, const Mat<T>& dy, Mat<T>* dx, bool param_grads) override;
  std::unique_ptr<Layer<T>> clone() const override { return std::make_unique<MaxPool2d>(*this); }

private:
  int kernel_, stride_;
};

template <class T>
class GlobalAvgPool final : public Layer<T> {
public:
  /// Averages each channel of `in` over its H x W pixels; output Shape{c, 1, 1}.
  explicit GlobalAvgPool(Shape in) : Layer<T>(in, Shape{in.c, 1, 1}) {}

  std::string kind() const override { return "globalavgpool"; }
  void forward(const Mat<T>& x, Mat<T>& y) const override;
  void backward(const Mat<T>& x, const Mat<T>& y, const Mat<T>& dy, Mat<T>* dx, bool param_grads) override;
  std::unique_ptr<Layer<T>> clone() const override { return std::make_unique<GlobalAvgPool>(*this); }
};

}  // namespace shm::nn
