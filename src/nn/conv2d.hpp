#pragma once
// 2-D convolution (cross-correlation, as in every deep-learning library) with square kernels, stride
// and zero padding, computed as im2col plus one Eigen matrix product per chunk of samples. Several
// small images are stacked into one patch matrix so the product stays large enough for Eigen's GEMM
// to run near its peak even on the deep 8x8 layers.

#include "core/rng.hpp"
#include "nn/layer.hpp"

namespace shm::nn {

template <class T>
class Conv2d final : public Layer<T> {
public:
  /// Zero-initialised convolution of `in` to `out_channels` maps with a kernel x kernel window;
  /// output side (side + 2 padding - kernel) / stride + 1. Throws core::Error("nn") if that is < 1.
  Conv2d(Shape in, int out_channels, int kernel, int stride = 1, int padding = 0);

  std::string kind() const override { return "conv2d"; }
  std::vector<std::int64_t> config() const override {
    return {this->outShape().c, kernel_, stride_, padding_};
  }
  void forward(const Mat<T>& x, Mat<T>& y) const override;
  void backward(const Mat<T>& x, const Mat<T>& y, const Mat<T>& dy, Mat<T>* dx, bool param_grads) override;
  std::vector<Param<T>*> params() override { return {&w_, &b_}; }
  std::unique_ptr<Layer<T>> clone() const override { return std::make_unique<Conv2d>(*this); }

  /// He-normal weights (fan-in C*k*k), zero bias.
  void initHe(core::Rng& rng);

  /// Weights (out_channels x in_channels*k*k, each row laid out c, ky, kx) and bias (out_channels x 1).
  Param<T>& weight() { return w_; }
  Param<T>& bias() { return b_; }

private:
  /// Samples per patch matrix for a batch of n.
  Eigen::Index chunk(Eigen::Index n) const;

  int kernel_, stride_, padding_;
  Param<T> w_, b_;
};

}  // namespace shm::nn
