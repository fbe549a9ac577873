#pragma once
// Central finite-difference checks of a layer's backward() in double precision. The scalar probed is
// L = sum(G .* f(x)) with a fixed random G, so dL/dy = G exercises every output of the layer.

#include <catch2/catch.hpp>

#include "core/rng.hpp"
#include "nn/layer.hpp"

#include <algorithm>
#include <cmath>

namespace shm::nn::test {

/// A matrix of standard normal draws.
inline Mat<double> randn(Eigen::Index rows, Eigen::Index cols, core::Rng& rng) {
  Mat<double> m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = rng.normal();
  return m;
}

/// |a - n| relative to their size, floored so entries near zero compare absolutely.
inline double relErr(double a, double n) { return std::abs(a - n) / std::max(1e-4, std::abs(a) + std::abs(n)); }

/// Probes up to `max_probes` entries (evenly spread) of `v` by central differences and returns the
/// worst relative error against `analytic`.
template <class F>
double probe(Mat<double>& v, const Mat<double>& analytic, F loss, int max_probes = 300) {
  const double h = 1e-5;
  const Eigen::Index step = std::max<Eigen::Index>(1, v.size() / max_probes);
  double worst = 0;
  for (Eigen::Index i = 0; i < v.size(); i += step) {
    const double keep = v.data()[i];
    v.data()[i] = keep + h;
    const double lp = loss();
    v.data()[i] = keep - h;
    const double lm = loss();
    v.data()[i] = keep;
    worst = std::max(worst, relErr(analytic.data()[i], (lp - lm) / (2 * h)));
  }
  return worst;
}

/// Checks dL/dx and dL/dparams of `layer` at input x (one column per sample).
inline void checkLayer(Layer<double>& layer, Mat<double> x, core::Rng& rng, double tol = 1e-6) {
  Mat<double> y;
  layer.forward(x, y);
  REQUIRE(y.rows() == layer.outShape().size());
  REQUIRE(y.cols() == x.cols());
  const Mat<double> g = randn(y.rows(), y.cols(), rng);
  for (Param<double>* p : layer.params()) p->grad.setZero();
  Mat<double> dx;
  layer.backward(x, y, g, &dx, true);
  REQUIRE(dx.rows() == x.rows());
  REQUIRE(dx.cols() == x.cols());
  auto loss = [&] {
    Mat<double> out;
    layer.forward(x, out);
    return (g.array() * out.array()).sum();
  };
  CHECK(probe(x, dx, loss) < tol);
  for (Param<double>* p : layer.params()) {
    const Mat<double> analytic = p->grad;
    CHECK(probe(p->value, analytic, loss) < tol);
  }
}

}  // namespace shm::nn::test
