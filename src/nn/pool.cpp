#include "nn/pool.hpp"

#include "core/error.hpp"

namespace shm::nn {
namespace {

Shape pooledShape(Shape in, int kernel, int stride) {
  if (kernel < 1 || stride < 1 || kernel > in.h || kernel > in.w)
    throw core::Error("nn", "maxpool2d: window " + std::to_string(kernel) + " does not fit input " + in.str());
  return Shape{in.c, (in.h - kernel) / stride + 1, (in.w - kernel) / stride + 1};
}

}  // namespace

template <class T>
MaxPool2d<T>::MaxPool2d(Shape in, int kernel, int stride)
    : Layer<T>(in, pooledShape(in, kernel, stride > 0 ? stride : kernel)),
      kernel_(kernel), stride_(stride > 0 ? stride : kernel) {}

template <class T>
void MaxPool2d<T>::forward(const Mat<T>& x, Mat<T>& y) const {
  const Shape in = this->inShape(), out = this->outShape();
  y.resize(out.size(), x.cols());
  for (Eigen::Index n = 0; n < x.cols(); ++n) {
    const T* src = x.col(n).data();
    T* dst = y.col(n).data();
    if (kernel_ == 2 && stride_ == 2) {
      // The common 2x2 case with fixed offsets, which the compiler unrolls and vectorises.
      for (int c = 0; c < in.c; ++c)
        for (int oy = 0; oy < out.h; ++oy) {
          const T* r0 = src + (c * in.h + 2 * oy) * in.w;
          const T* r1 = r0 + in.w;
          T* o = dst + (c * out.h + oy) * out.w;
          for (int ox = 0; ox < out.w; ++ox)
            o[ox] = std::max(std::max(r0[2 * ox], r0[2 * ox + 1]), std::max(r1[2 * ox], r1[2 * ox + 1]));
        }
      continue;
    }
    for (int c = 0; c < in.c; ++c)
      for (int oy = 0; oy < out.h; ++oy)
        for (int ox = 0; ox < out.w; ++ox) {
          const T* win = src + (c * in.h + oy * stride_) * in.w + ox * stride_;
          T m = win[0];
          for (int ky = 0; ky < kernel_; ++ky)
            for (int kx = 0; kx < kernel_; ++kx) m = std::max(m, win[ky * in.w + kx]);
          dst[(c * out.h + oy) * out.w + ox] = m;
        }
  }
}

template <class T>
void MaxPool2d<T>::backward(const Mat<T>& x, const Mat<T>& y, const Mat<T>& dy, Mat<T>* dx, bool /*param_grads*/) {
  if (!dx) return;
  const Shape in = this->inShape(), out = this->outShape();
  dx->setZero(in.size(), x.cols());
  for (Eigen::Index n = 0; n < x.cols(); ++n) {
    const T* src = x.col(n).data();
    T* d = dx->col(n).data();
    for (int c = 0; c < in.c; ++c)
      for (int oy = 0; oy < out.h; ++oy)
        for (int ox = 0; ox < out.w; ++ox) {
          const Eigen::Index o = (c * out.h + oy) * out.w + ox;
          const int base = (c * in.h + oy * stride_) * in.w + ox * stride_;
          // The argmax is found again from x and y rather than stored, keeping the layer cache-free.
          bool done = false;
          for (int ky = 0; ky < kernel_ && !done; ++ky)
            for (int kx = 0; kx < kernel_ && !done; ++kx)
              if (src[base + ky * in.w + kx] == y(o, n)) {
                d[base + ky * in.w + kx] += dy(o, n);
                done = true;
              }
        }
  }
}

template <class T>
void GlobalAvgPool<T>::forward(const Mat<T>& x, Mat<T>& y) const {
  const Shape in = this->inShape();
  const Eigen::Index hw = Eigen::Index(in.h) * in.w;
  y.resize(in.c, x.cols());
  for (Eigen::Index n = 0; n < x.cols(); ++n)
    for (int c = 0; c < in.c; ++c) y(c, n) = x.col(n).segment(c * hw, hw).mean();
}

template <class T>
void GlobalAvgPool<T>::backward(const Mat<T>& x, const Mat<T>& /*y*/, const Mat<T>& dy, Mat<T>* dx, bool /*param_grads*/) {
  if (!dx) return;
  const Shape in = this->inShape();
  const Eigen::Index hw = Eigen::Index(in.h) * in.w;
  dx->resize(in.size(), x.cols());
  for (Eigen::Index n = 0; n < x.cols(); ++n)
    for (int c = 0; c < in.c; ++c) dx->col(n).segment(c * hw, hw).setConstant(dy(c, n) / T(hw));
}

template class MaxPool2d<float>;
template class MaxPool2d<double>;
template class GlobalAvgPool<float>;
template class GlobalAvgPool<double>;

}  // namespace shm::nn
