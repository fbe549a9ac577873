#include <catch2/catch.hpp>

#include "core/rng.hpp"
#include "rl/categorical.hpp"
#include "rl/ppo_loss.hpp"

#include <algorithm>
#include <cmath>

using namespace shm;
using namespace shm::rl;

namespace {

// A random minibatch whose old log-probabilities sit around the current ones, so the ratios fall
// both inside and outside the clip range, and whose old values straddle the value-clip range.
Minibatch<double> randomBatch(ActorCritic<double>& ac, int n, core::Rng& rng) {
  const int A = ac.numActions(), S = ac.observationSize();
  Minibatch<double> mb;
  mb.obs.resize(S, n);
  for (Eigen::Index i = 0; i < mb.obs.size(); ++i) mb.obs.data()[i] = rng.normal();
  mb.masks.resize(A, n);
  mb.actions.resize(std::size_t(n));
  for (int j = 0; j < n; ++j) {
    for (int a = 0; a < A; ++a) mb.masks(a, j) = rng.bernoulli(0.7);
    mb.masks(int(rng.index(std::uint64_t(A))), j) = true;
    int a;
    do a = int(rng.index(std::uint64_t(A)));
    while (!mb.masks(a, j));
    mb.actions[std::size_t(j)] = a;
    int t;  // a teacher action on two samples in three, valid under the mask
    do t = int(rng.index(std::uint64_t(A)));
    while (!mb.masks(t, j));
    mb.teacher_actions.push_back(j % 3 == 2 ? -1 : t);
  }
  const nn::Mat<double> logp = maskedLogSoftmax<double>(ac.actor().predict(mb.obs), mb.masks);
  const nn::Mat<double> v = ac.critic().predict(mb.obs);
  mb.old_log_probs.resize(n);
  mb.old_values.resize(n);
  mb.advantages.resize(n);
  mb.returns.resize(n);
  for (int j = 0; j < n; ++j) {
    mb.old_log_probs[j] = logp(mb.actions[std::size_t(j)], j) + 0.4 * rng.normal();
    mb.old_values[j] = v(0, j) + 0.5 * rng.normal();
    mb.advantages[j] = rng.normal();
    mb.returns[j] = rng.normal();
  }
  return mb;
}

// Worst relative error of the analytic gradient against central differences over every parameter,
// floored at 1e-4 so entries near zero (where rounding of the loss dominates) compare absolutely.
// `loss(ac, mb, gradients)` is the total loss; with gradients it adds them to the networks'.
template <typename Loss>
double worstGradError(std::uint64_t seed, Loss loss) {
  core::Rng rng(seed);
  ActorCritic<double> ac(6, 4, {12, 10}, rng);
  const Minibatch<double> mb = randomBatch(ac, 16, rng);
  ac.zeroGrads();
  loss(ac, mb, true);
  const nn::Vec<double> analytic = ac.flatGrads();
  nn::Vec<double> p = ac.flatParams();
  const double h = 1e-6;
  double worst = 0;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    const double keep = p[i];
    p[i] = keep + h;
    ac.setFlatParams(p);
    const double up = loss(ac, mb, false);
    p[i] = keep - h;
    ac.setFlatParams(p);
    const double down = loss(ac, mb, false);
    p[i] = keep;
    const double numeric = (up - down) / (2 * h);
    worst = std::max(worst, std::abs(numeric - analytic[i]) / std::max(1e-4, std::abs(numeric) + std::abs(analytic[i])));
  }
  return worst;
}

double worstGradError(const rl::PpoConfig& cfg, std::uint64_t seed, double kickstart_coef = 0.0) {
  return worstGradError(seed, [&](ActorCritic<double>& ac, const Minibatch<double>& mb, bool g) {
    return ppoLoss(ac, mb, cfg, g, std::nullopt, kickstart_coef).total;
  });
}

}  // namespace

TEST_CASE("the PPO loss gradient matches finite differences (double precision)", "[rl]") {
  rl::PpoConfig cfg;
  cfg.entropy_coef = 0.05;  // exercise the entropy term, which is off by default
  SECTION("unclipped value loss") {
    cfg.value_clip = 0.0;
    CHECK(worstGradError(cfg, 11) < 1e-5);
  }
  SECTION("clipped value loss") {
    cfg.value_clip = 0.3;
    CHECK(worstGradError(cfg, 12) < 1e-5);
  }
  SECTION("tight surrogate clip") {
    cfg.clip = 0.05;
    CHECK(worstGradError(cfg, 13) < 1e-5);
  }
  SECTION("with the kickstarting cross-entropy to a teacher") {
    CHECK(worstGradError(cfg, 15, 0.7) < 1e-5);
  }
}

TEST_CASE("the behaviour-cloning loss gradient matches finite differences (double precision)", "[rl]") {
  const rl::PpoConfig cfg;
  CHECK(worstGradError(16, [&](ActorCritic<double>& ac, const Minibatch<double>& mb, bool g) {
          return cloneLoss(ac, mb, cfg, g).total;
        }) < 1e-5);
}

TEST_CASE("the teacher terms are the cross-entropy to the teacher's action over the taught samples", "[rl]") {
  core::Rng rng(17);
  ActorCritic<double> ac(3, 3, {5}, rng);
  Minibatch<double> mb = randomBatch(ac, 9, rng);
  const nn::Mat<double> logp = maskedLogSoftmax<double>(ac.actor().predict(mb.obs), mb.masks);
  const nn::Mat<double> v = ac.critic().predict(mb.obs);
  double ce = 0, value = 0, agree = 0;
  int taught = 0;
  for (int j = 0; j < 9; ++j) {
    const int t = mb.teacher_actions[std::size_t(j)];
    if (t < 0) continue;
    ++taught;
    ce -= logp(t, j);
    value += (v(0, j) - mb.returns[j]) * (v(0, j) - mb.returns[j]);
    Eigen::Index best = 0;
    for (Eigen::Index k = 0; k < 3; ++k)
      if (mb.masks(k, j) && (!mb.masks(best, j) || logp(k, j) > logp(best, j))) best = k;
    agree += best == t;
  }
  REQUIRE(taught == 6);
  const rl::PpoConfig cfg;
  const CloneParts c = cloneLoss(ac, mb, cfg, false);
  CHECK(c.cross_entropy == Approx(ce / taught));
  CHECK(c.value == Approx(value / taught));
  CHECK(c.agreement == Approx(agree / taught));
  CHECK(c.total == Approx(c.cross_entropy + cfg.value_coef * c.value));

  // In the PPO loss the term is weighed by its coefficient and adds to the plain loss.
  const LossParts plain = ppoLoss(ac, mb, cfg, false);
  const LossParts kick = ppoLoss(ac, mb, cfg, false, std::nullopt, 0.5);
  CHECK(plain.kickstart == Approx(ce / taught));
  CHECK(kick.total == Approx(plain.total + 0.5 * ce / 9));  // per sample of the minibatch, as the gradient
  for (int& t : mb.teacher_actions) t = -1;
  CHECK_THROWS_WITH(cloneLoss(ac, mb, cfg, false), Catch::Contains("no sample carries a teacher action"));
  const LossParts untaught = ppoLoss(ac, mb, cfg, false, std::nullopt, 0.5);
  CHECK(untaught.kickstart == 0);
  CHECK(untaught.total == Approx(plain.policy + cfg.entropy_coef * plain.entropy + cfg.value_coef * plain.value));
}

TEST_CASE("the PPO loss parts follow their definitions at ratio 1", "[rl]") {
  core::Rng rng(14);
  ActorCritic<double> ac(3, 3, {5}, rng);
  Minibatch<double> mb = randomBatch(ac, 8, rng);
  const nn::Mat<double> logp = maskedLogSoftmax<double>(ac.actor().predict(mb.obs), mb.masks);
  for (int j = 0; j < 8; ++j) mb.old_log_probs[j] = logp(mb.actions[std::size_t(j)], j);
  rl::PpoConfig cfg;
  const LossParts l = ppoLoss(ac, mb, cfg, false);
  // With r = 1 the surrogate is -mean(normalised A) = 0, KL and clip fraction vanish.
  CHECK(l.policy == Approx(0).margin(1e-12));
  CHECK(l.approx_kl == Approx(0).margin(1e-12));
  CHECK(l.clip_fraction == 0);
  const nn::Mat<double> v = ac.critic().predict(mb.obs);
  CHECK(l.value == Approx((v.row(0).transpose() - mb.returns).squaredNorm() / 8));
  CHECK(l.entropy == Approx(-maskedEntropy<double>(logp, mb.masks).mean()));
  CHECK(l.total == Approx(l.policy + cfg.value_coef * l.value));
}
