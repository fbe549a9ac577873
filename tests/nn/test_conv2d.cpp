#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "gradcheck.hpp"
#include "nn/conv2d.hpp"

using namespace shm::nn;

namespace {

// Direct convolution by definition, the reference for the im2col path.
Mat<double> naiveConv(Conv2d<double>& conv, const Mat<double>& x, int k, int s, int p) {
  const Shape in = conv.inShape(), out = conv.outShape();
  Mat<double> y(out.size(), x.cols());
  for (Eigen::Index n = 0; n < x.cols(); ++n)
    for (int co = 0; co < out.c; ++co)
      for (int oy = 0; oy < out.h; ++oy)
        for (int ox = 0; ox < out.w; ++ox) {
          double acc = conv.bias().value(co, 0);
          for (int ci = 0; ci < in.c; ++ci)
            for (int ky = 0; ky < k; ++ky)
              for (int kx = 0; kx < k; ++kx) {
                const int iy = oy * s - p + ky, ix = ox * s - p + kx;
                if (iy < 0 || ix < 0 || iy >= in.h || ix >= in.w) continue;
                acc += conv.weight().value(co, (ci * k + ky) * k + kx) * x((ci * in.h + iy) * in.w + ix, n);
              }
          y((co * out.h + oy) * out.w + ox, n) = acc;
        }
  return y;
}

struct Case {
  Shape in;
  int out, k, s, p, batch;
};

}  // namespace

TEST_CASE("conv2d output sizes follow (side + 2p - k) / s + 1", "[nn]") {
  CHECK(Conv2d<float>(Shape{3, 64, 64}, 8, 3, 1, 1).outShape() == Shape{8, 64, 64});
  CHECK(Conv2d<float>(Shape{3, 64, 64}, 8, 3, 2, 1).outShape() == Shape{8, 32, 32});
  CHECK(Conv2d<float>(Shape{1, 7, 5}, 2, 3, 2, 0).outShape() == Shape{2, 3, 2});
  CHECK_THROWS_AS(Conv2d<float>(Shape{1, 2, 2}, 2, 5, 1, 0), shm::core::Error);
}

TEST_CASE("conv2d forward equals direct convolution for strides, paddings and chunked batches", "[nn]") {
  shm::core::Rng rng(11);
  // The last case has a 32x32 output, so a batch of 5 is split over several patch matrices.
  for (Case c : {Case{{1, 5, 5}, 2, 3, 1, 0, 2}, Case{{3, 6, 7}, 4, 3, 1, 1, 3}, Case{{2, 9, 8}, 3, 3, 2, 1, 2},
                 Case{{2, 8, 8}, 2, 2, 2, 0, 2}, Case{{2, 7, 7}, 3, 5, 3, 2, 1}, Case{{2, 32, 32}, 3, 3, 1, 1, 5}}) {
    Conv2d<double> conv(c.in, c.out, c.k, c.s, c.p);
    conv.weight().value = test::randn(conv.weight().value.rows(), conv.weight().value.cols(), rng);
    conv.bias().value = test::randn(c.out, 1, rng);
    const Mat<double> x = test::randn(c.in.size(), c.batch, rng);
    Mat<double> y;
    conv.forward(x, y);
    CHECK((y - naiveConv(conv, x, c.k, c.s, c.p)).cwiseAbs().maxCoeff() < 1e-10);
  }
}

TEST_CASE("conv2d gradients match finite differences with stride and padding", "[nn]") {
  shm::core::Rng rng(12);
  for (Case c : {Case{{1, 5, 5}, 2, 3, 1, 0, 2}, Case{{3, 6, 7}, 4, 3, 1, 1, 2}, Case{{2, 9, 8}, 3, 3, 2, 1, 2},
                 Case{{2, 7, 7}, 3, 5, 3, 2, 2}, Case{{2, 32, 32}, 2, 3, 1, 1, 3}}) {
    Conv2d<double> conv(c.in, c.out, c.k, c.s, c.p);
    conv.initHe(rng);
    conv.bias().value = test::randn(c.out, 1, rng);
    test::checkLayer(conv, test::randn(c.in.size(), c.batch, rng), rng);
  }
}

TEST_CASE("conv2d float forward agrees with double", "[nn]") {
  shm::core::Rng rng(13);
  Conv2d<double> cd(Shape{3, 16, 16}, 8, 3, 1, 1);
  cd.initHe(rng);
  Conv2d<float> cf(Shape{3, 16, 16}, 8, 3, 1, 1);
  cf.weight().value = cd.weight().value.cast<float>();
  const Mat<double> x = test::randn(3 * 16 * 16, 4, rng);
  Mat<double> yd;
  Mat<float> yf;
  cd.forward(x, yd);
  cf.forward(x.cast<float>(), yf);
  CHECK((yf.cast<double>() - yd).cwiseAbs().maxCoeff() < 1e-4);
}
