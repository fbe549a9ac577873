#include "nn/init.hpp"

#include <Eigen/QR>

#include <cmath>

namespace shm::nn {

template <class T>
void heNormal(Mat<T>& w, int fan_in, core::Rng& rng) {
  const double sd = std::sqrt(2.0 / double(fan_in));
  for (Eigen::Index j = 0; j < w.cols(); ++j)
    for (Eigen::Index i = 0; i < w.rows(); ++i) w(i, j) = T(sd * rng.normal());
}

template <class T>
void orthogonal(Mat<T>& w, double gain, core::Rng& rng) {
  const Eigen::Index rows = w.rows(), cols = w.cols();
  // QR of a tall Gaussian matrix gives orthonormal columns; for a wide target we factor its transpose.
  const bool wide = rows < cols;
  const Eigen::Index m = wide ? cols : rows, n = wide ? rows : cols;
  Eigen::MatrixXd a(m, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < m; ++i) a(i, j) = rng.normal();
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(m, n);
  const Eigen::MatrixXd r = qr.matrixQR().topLeftCorner(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    if (r(j, j) < 0) q.col(j) = -q.col(j);
  q *= gain;
  if (wide)
    w = q.transpose().template cast<T>();
  else
    w = q.template cast<T>();
}

template void heNormal<float>(Mat<float>&, int, core::Rng&);
template void heNormal<double>(Mat<double>&, int, core::Rng&);
template void orthogonal<float>(Mat<float>&, double, core::Rng&);
template void orthogonal<double>(Mat<double>&, double, core::Rng&);

}  // namespace shm::nn
