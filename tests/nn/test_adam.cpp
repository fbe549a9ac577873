#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "nn/adam.hpp"

#include <cmath>

using namespace shm::nn;

namespace {

// Textbook Adam (Kingma & Ba, Algorithm 1) on one scalar, the reference for the vectorised version.
struct ScalarAdam {
  AdamConfig c;
  double m = 0, v = 0;
  int t = 0;
  double step(double p, double g) {
    ++t;
    m = c.beta1 * m + (1 - c.beta1) * g;
    v = c.beta2 * v + (1 - c.beta2) * g * g;
    const double mh = c.bias_correction ? m / (1 - std::pow(c.beta1, t)) : m;
    const double vh = c.bias_correction ? v / (1 - std::pow(c.beta2, t)) : v;
    return p - c.lr * mh / (std::sqrt(vh) + c.eps);
  }
};

}  // namespace

TEST_CASE("adam matches the textbook update, with and without bias correction", "[nn]") {
  for (bool bc : {true, false}) {
    AdamConfig cfg;
    cfg.lr = 0.1;
    cfg.eps = 1e-5;
    cfg.bias_correction = bc;
    Param<double> p;
    p.resize(2, 1);
    p.value << 1.0, -2.0;
    Adam<double> opt(cfg);
    ScalarAdam r0{cfg}, r1{cfg};
    double q0 = 1.0, q1 = -2.0;
    for (int k = 0; k < 6; ++k) {
      p.grad << 0.5 * (k + 1), -0.3 + 0.1 * k;
      q0 = r0.step(q0, p.grad(0, 0));
      q1 = r1.step(q1, p.grad(1, 0));
      opt.step({{&p, false}});
      CHECK(p.value(0, 0) == Approx(q0).epsilon(1e-12));
      CHECK(p.value(1, 0) == Approx(q1).epsilon(1e-12));
    }
    CHECK(opt.state().step == 6);
  }
  // The first bias-corrected step moves each coordinate by lr against its gradient's sign.
  Param<double> p;
  p.resize(1, 1);
  p.grad(0, 0) = 0.5;
  Adam<double> opt(AdamConfig{0.1, 0.9, 0.999, 1e-12, true});
  opt.step({{&p, false}});
  CHECK(p.value(0, 0) == Approx(-0.1));
}

TEST_CASE("adam minimises a quadratic and leaves frozen tensors alone", "[nn]") {
  Param<float> a, b;
  a.resize(3, 1);
  b.resize(2, 1);
  a.value << 3, -1, 2;
  b.value << 5, 5;
  Adam<float> opt(AdamConfig{0.05});
  for (int k = 0; k < 500; ++k) {
    a.grad = 2 * (a.value.array() - 1).matrix();  // d/da |a - 1|^2
    b.grad = 2 * b.value;
    opt.step({{&a, false}, {&b, true}});
  }
  CHECK((a.value.array() - 1).abs().maxCoeff() < 1e-2);
  CHECK(b.value(0, 0) == 5);
  CHECK(opt.state().m.tail(2).isZero());
  CHECK_THROWS_AS(opt.step({{&a, false}}), shm::core::Error);
}

TEST_CASE("adam state restores for a bitwise identical resume", "[nn]") {
  auto run = [](int steps, Adam<float>& opt, Param<float>& p) {
    for (int k = 0; k < steps; ++k) {
      p.grad = p.value.array().sin().matrix();
      opt.step({{&p, false}});
    }
  };
  Param<float> p, q;
  p.resize(4, 3);
  p.value.setConstant(0.7f);
  p.value(2, 1) = -1.5f;
  q = p;
  Adam<float> a(AdamConfig{0.01});
  run(10, a, p);
  Adam<float> b(AdamConfig{0.01});
  run(4, b, q);
  Adam<float> resumed(AdamConfig{0.01});
  resumed.setState(b.state());
  run(6, resumed, q);
  CHECK(p.value == q.value);
  CHECK(a.state().v == resumed.state().v);
}

TEST_CASE("adam scales each tensor's step by its learning-rate factor", "[nn]") {
  Param<double> a, b, c;
  for (Param<double>* p : {&a, &b, &c}) {
    p->resize(1, 1);
    p->grad << 2.0;
  }
  AdamConfig cfg;
  cfg.lr = 0.1;
  Adam<double> opt(cfg);
  opt.step({{&a, false}, {&b, false, 0.25}, {&c, false, 0.0}});
  ScalarAdam ref{cfg};
  CHECK(a.value(0, 0) == Approx(ref.step(0.0, 2.0)));
  CHECK(b.value(0, 0) == Approx(0.25 * a.value(0, 0)));
  CHECK(c.value(0, 0) == 0.0);  // factor 0: trained moments, no movement
}

TEST_CASE("global gradient norm clipping scales all unfrozen gradients together", "[nn]") {
  Param<double> a, b, c;
  a.resize(1, 2);
  b.resize(1, 1);
  c.resize(1, 1);
  a.grad << 3, 0;
  b.grad << 4;
  c.grad << 100;  // frozen: neither counted nor scaled
  const std::vector<ParamRef<double>> ps{{&a, false}, {&b, false}, {&c, true}};
  CHECK(gradNorm(ps) == Approx(5.0));
  CHECK(clipGradNorm(ps, 0.5) == Approx(5.0));
  CHECK(gradNorm(ps) == Approx(0.5).epsilon(1e-5));
  CHECK(a.grad(0, 0) / b.grad(0, 0) == Approx(0.75));
  CHECK(c.grad(0, 0) == 100);
  CHECK(clipGradNorm(ps, 10.0) == Approx(0.5).epsilon(1e-5));  // under the limit: unchanged
  CHECK(gradNorm(ps) == Approx(0.5).epsilon(1e-5));
}
