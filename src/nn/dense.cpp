#include "nn/dense.hpp"

#include "nn/init.hpp"

namespace shm::nn {

template <class T>
Dense<T>::Dense(Shape in, int out) : Layer<T>(in, Shape{out, 1, 1}) {
  w_.resize(out, in.size());
  b_.resize(out, 1);
}

template <class T>
void Dense<T>::forward(const Mat<T>& x, Mat<T>& y) const {
  y.noalias() = w_.value * x;
  y.colwise() += b_.value.col(0);
}

template <class T>
void Dense<T>::backward(const Mat<T>& x, const Mat<T>& /*y*/, const Mat<T>& dy, Mat<T>* dx, bool param_grads) {
  if (param_grads) {
    w_.grad.noalias() += dy * x.transpose();
    b_.grad.col(0) += dy.rowwise().sum();
  }
  if (dx) dx->noalias() = w_.value.transpose() * dy;
}

template <class T>
void Dense<T>::initHe(core::Rng& rng) {
  heNormal(w_.value, int(w_.value.cols()), rng);
  b_.value.setZero();
}

template <class T>
void Dense<T>::initOrthogonal(double gain, core::Rng& rng) {
  orthogonal(w_.value, gain, rng);
  b_.value.setZero();
}

template class Dense<float>;
template class Dense<double>;

}  // namespace shm::nn
