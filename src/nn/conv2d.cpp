#include "nn/conv2d.hpp"

#include "core/error.hpp"
#include "nn/init.hpp"
#include "nn/scratch.hpp"

#include <algorithm>

namespace shm::nn {
namespace {

// Geometry shared by im2col and col2im.
struct Geo {
  int c, h, w, k, s, p, ho, wo;
  // Range [lo, hi) of output columns whose input column ox*s - p + kx lies inside the image.
  int oxLo(int kx) const { return kx >= p ? 0 : std::min(wo, (p - kx + s - 1) / s); }
  int oxHi(int kx) const {
    const int last = w - 1 + p - kx;
    return last < 0 ? 0 : std::min(wo, last / s + 1);
  }
};

// Writes one sample's patches into column-major storage: row = output pixel (oy*wo + ox), column
// j = (ci*k + ky)*k + kx, columns `ld` apart. Each column is one shifted copy of an input plane, so
// the inner loop is a (strided) row copy.
template <class T>
void im2col(const T* x, const Geo& g, T* patches, Eigen::Index ld) {
  for (int ci = 0; ci < g.c; ++ci)
    for (int ky = 0; ky < g.k; ++ky)
      for (int kx = 0; kx < g.k; ++kx) {
        T* col = patches + Eigen::Index((ci * g.k + ky) * g.k + kx) * ld;
        const int lo = g.oxLo(kx), hi = std::max(g.oxLo(kx), g.oxHi(kx));
        for (int oy = 0; oy < g.ho; ++oy) {
          T* dst = col + oy * g.wo;
          const int iy = oy * g.s - g.p + ky;
          if (iy < 0 || iy >= g.h) {
            std::fill(dst, dst + g.wo, T(0));
            continue;
          }
          const T* row = x + (ci * g.h + iy) * g.w;
          const int off = kx - g.p;
          std::fill(dst, dst + lo, T(0));
          if (g.s == 1)
            std::copy(row + lo + off, row + hi + off, dst + lo);
          else if (g.s == 2)  // a constant stride lets the compiler vectorise the gather
            for (int ox = lo; ox < hi; ++ox) dst[ox] = row[2 * ox + off];
          else
            for (int ox = lo; ox < hi; ++ox) dst[ox] = row[ox * g.s + off];
          std::fill(dst + hi, dst + g.wo, T(0));
        }
      }
}

// The adjoint of im2col: adds every patch entry back onto the input pixel it was copied from.
template <class T>
void col2im(const T* patches, Eigen::Index ld, const Geo& g, T* dx) {
  for (int ci = 0; ci < g.c; ++ci)
    for (int ky = 0; ky < g.k; ++ky)
      for (int kx = 0; kx < g.k; ++kx) {
        const T* col = patches + Eigen::Index((ci * g.k + ky) * g.k + kx) * ld;
        const int lo = g.oxLo(kx), hi = g.oxHi(kx);
        for (int oy = 0; oy < g.ho; ++oy) {
          const int iy = oy * g.s - g.p + ky;
          if (iy < 0 || iy >= g.h) continue;
          const T* src = col + oy * g.wo;
          T* row = dx + (ci * g.h + iy) * g.w;
          const int off = kx - g.p;
          for (int ox = lo; ox < hi; ++ox) row[ox * g.s + off] += src[ox];
        }
      }
}

Shape outShapeOf(Shape in, int out_channels, int kernel, int stride, int padding) {
  if (out_channels < 1 || kernel < 1 || stride < 1 || padding < 0)
    throw core::Error("nn", "conv2d: channels, kernel and stride must be >= 1 and padding >= 0");
  const int ho = (in.h + 2 * padding - kernel) / stride + 1;
  const int wo = (in.w + 2 * padding - kernel) / stride + 1;
  if (in.h + 2 * padding < kernel || in.w + 2 * padding < kernel || ho < 1 || wo < 1)
    throw core::Error("nn", "conv2d: kernel " + std::to_string(kernel) + " does not fit input " + in.str());
  return Shape{out_channels, ho, wo};
}

}  // namespace

template <class T>
Conv2d<T>::Conv2d(Shape in, int out_channels, int kernel, int stride, int padding)
    : Layer<T>(in, outShapeOf(in, out_channels, kernel, stride, padding)),
      kernel_(kernel), stride_(stride), padding_(padding) {
  w_.resize(out_channels, Eigen::Index(in.c) * kernel * kernel);
  b_.resize(out_channels, 1);
}

template <class T>
Eigen::Index Conv2d<T>::chunk(Eigen::Index n) const {
  // About 2048 patch rows per product: large enough for GEMM efficiency, small enough that the
  // patch matrix of a deep layer stays in the L2/L3 caches.
  const Eigen::Index hw = Eigen::Index(this->outShape().h) * this->outShape().w;
  return std::clamp<Eigen::Index>(2048 / hw, 1, std::max<Eigen::Index>(n, 1));
}

template <class T>
void Conv2d<T>::forward(const Mat<T>& x, Mat<T>& y) const {
  const Shape in = this->inShape(), out = this->outShape();
  const Geo g{in.c, in.h, in.w, kernel_, stride_, padding_, out.h, out.w};
  const Eigen::Index n = x.cols(), hw = Eigen::Index(out.h) * out.w, cs = chunk(n);
  y.resize(out.size(), n);
  auto patches = detail::scratch<T>(0, cs * hw, w_.value.cols());
  auto prod = detail::scratch<T>(1, cs * hw, out.c);
  for (Eigen::Index s0 = 0; s0 < n; s0 += cs) {
    const Eigen::Index m = std::min(cs, n - s0);
    for (Eigen::Index s = 0; s < m; ++s) im2col(x.col(s0 + s).data(), g, patches.data() + s * hw, patches.rows());
    prod.topRows(m * hw).noalias() = patches.topRows(m * hw) * w_.value.transpose();
    for (Eigen::Index s = 0; s < m; ++s)
      for (int c = 0; c < out.c; ++c)
        y.col(s0 + s).segment(c * hw, hw) = prod.col(c).segment(s * hw, hw).array() + b_.value(c, 0);
  }
}

template <class T>
void Conv2d<T>::backward(const Mat<T>& x, const Mat<T>& /*y*/, const Mat<T>& dy, Mat<T>* dx, bool param_grads) {
  const Shape in = this->inShape(), out = this->outShape();
  const Geo g{in.c, in.h, in.w, kernel_, stride_, padding_, out.h, out.w};
  const Eigen::Index n = x.cols(), hw = Eigen::Index(out.h) * out.w, cs = chunk(n);
  const Eigen::Index kk = w_.value.cols();
  if (dx) dx->setZero(in.size(), n);
  auto dprod = detail::scratch<T>(1, cs * hw, out.c);
  auto patches = detail::scratch<T>(0, param_grads ? cs * hw : 0, kk);
  auto dpatches = detail::scratch<T>(2, dx ? cs * hw : 0, kk);
  for (Eigen::Index s0 = 0; s0 < n; s0 += cs) {
    const Eigen::Index m = std::min(cs, n - s0), rows = m * hw;
    for (Eigen::Index s = 0; s < m; ++s)
      for (int c = 0; c < out.c; ++c) dprod.col(c).segment(s * hw, hw) = dy.col(s0 + s).segment(c * hw, hw);
    if (param_grads) {
      for (Eigen::Index s = 0; s < m; ++s) im2col(x.col(s0 + s).data(), g, patches.data() + s * hw, patches.rows());
      w_.grad.noalias() += dprod.topRows(rows).transpose() * patches.topRows(rows);
      b_.grad.col(0) += dprod.topRows(rows).colwise().sum().transpose();
    }
    if (dx) {
      dpatches.topRows(rows).noalias() = dprod.topRows(rows) * w_.value;
      for (Eigen::Index s = 0; s < m; ++s)
        col2im(dpatches.data() + s * hw, dpatches.rows(), g, dx->col(s0 + s).data());
    }
  }
}

template <class T>
void Conv2d<T>::initHe(core::Rng& rng) {
  heNormal(w_.value, int(w_.value.cols()), rng);
  b_.value.setZero();
}

template class Conv2d<float>;
template class Conv2d<double>;

}  // namespace shm::nn
