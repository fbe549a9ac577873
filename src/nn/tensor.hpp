#pragma once
// Tensor conventions of the nn module. A batch is a column-major Eigen matrix with one column per
// sample; an image sample is its C x H x W values in C-major order (index c*H*W + y*W + x), i.e. NCHW
// with N as the column index. Dense inputs are the same matrix with Shape{n, 1, 1}. Keeping one
// plain matrix type lets the layers hand whole batches to Eigen's GEMM without reshaping copies.

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace shm::nn {

/// A batch: rows = features of one sample, columns = samples.
template <class T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
/// A flat vector (parameters, gradients, optimiser moments).
template <class T>
using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;

/// Shape of one sample: channels, height, width (a feature vector is {n, 1, 1}).
struct Shape {
  int c = 1, h = 1, w = 1;
  /// Number of scalars in one sample.
  int size() const { return c * h * w; }
  bool operator==(const Shape&) const = default;
  /// "CxHxW", for messages.
  std::string str() const { return std::to_string(c) + "x" + std::to_string(h) + "x" + std::to_string(w); }
};

/// A trainable tensor: its value and the gradient accumulated by backward passes, same shape.
template <class T>
struct Param {
  Mat<T> value;
  Mat<T> grad;
  /// Sets value to the given shape, zero, and the gradient to match.
  void resize(Eigen::Index rows, Eigen::Index cols) {
    value = Mat<T>::Zero(rows, cols);
    grad = Mat<T>::Zero(rows, cols);
  }
};

/// A parameter as the optimiser sees it: the tensor, whether its layer is frozen, and its layer's
/// learning-rate factor (fine-tuning moves a pre-trained layer more gently than a fresh head).
template <class T>
struct ParamRef {
  Param<T>* param;
  bool frozen;
  double lr_scale = 1.0;
};

}  // namespace shm::nn
