#include "rl/ppo.hpp"

#include "core/error.hpp"
#include "rl/gae.hpp"
#include "rl/ppo_loss.hpp"
#include "rl/seeds.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace shm::rl {
namespace {

nn::AdamConfig adamConfig(const PpoConfig& cfg) {
  nn::AdamConfig a;
  a.lr = cfg.learning_rate;
  a.eps = cfg.adam_eps;
  return a;
}

const PpoConfig& validated(const PpoConfig& cfg) {
  validate(cfg);
  return cfg;
}

ActorCritic<float> initialModel(int obs_size, int num_actions, const PpoConfig& cfg, std::uint64_t seed) {
  core::Rng rng(deriveSeed(seed, Stream::Init, 0));
  return ActorCritic<float>(obs_size, num_actions, cfg.hidden, rng);
}

// Mean and unbiased sd of the advantages of every rank's minibatch together.
AdvantageStats groupAdvantageStats(const Collective& group, const nn::Vec<float>& adv) {
  std::array<double, 3> s{double(adv.size()), 0, 0};
  for (float a : adv) {
    s[1] += a;
    s[2] += double(a) * a;
  }
  group.allreduceSum(s);
  AdvantageStats st;
  st.mean = s[1] / s[0];
  st.sd = s[0] > 1 ? std::sqrt(std::max(0.0, (s[2] - s[1] * st.mean) / (s[0] - 1))) : 0.0;
  return st;
}

}  // namespace

Ppo::Ppo(int obs_size, int num_actions, const PpoConfig& cfg, std::uint64_t seed)
    : cfg_(validated(cfg)), seed_(seed), model_(initialModel(obs_size, num_actions, cfg_, seed)),
      adam_(adamConfig(cfg)) {}

double Ppo::learningRate(std::int64_t index, std::int64_t total) const {
  if (!cfg_.anneal_lr || total <= 0) return cfg_.learning_rate;
  const double frac = 1.0 - double(std::min(index, total - 1)) / double(total);
  return frac * cfg_.learning_rate;
}

double Ppo::kickstartCoef(std::int64_t steps) const {
  if (cfg_.kickstart_coef <= 0 || cfg_.kickstart_steps <= 0 || steps >= cfg_.kickstart_steps) return 0.0;
  return cfg_.kickstart_coef * (1.0 - double(steps) / double(cfg_.kickstart_steps));
}

UpdateStats Ppo::update(const RolloutBuffer& buf, std::int64_t index, double lr, double kickstart_coef) {
  if (!buf.finished()) throw core::Error("rl", "ppo: update() on a buffer without advantages (finish() it first)");
  adam_.setLearningRate(lr);
  UpdateStats st;
  st.learning_rate = lr;
  st.kickstart_coef = kickstart_coef;
  st.explained_variance = explainedVariance(buf.values().head(buf.size()), buf.returns());
  core::Rng rng(deriveSeed(seed_, Stream::Minibatch, std::uint64_t(index)));
  std::vector<int> order(std::size_t(buf.size()));
  std::vector<nn::ParamRef<float>> params = model_.params();
  double kl_sum = 0;
  int kl_count = 0;
  const bool shared = group_ && group_->size() > 1;
  for (int epoch = 0; epoch < cfg_.epochs && !st.early_stopped; ++epoch) {
    std::iota(order.begin(), order.end(), 0);
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[std::size_t(rng.index(i))]);
    for (std::size_t start = 0; start < order.size(); start += std::size_t(cfg_.minibatch)) {
      const std::size_t end = std::min(order.size(), start + std::size_t(cfg_.minibatch));
      const Minibatch<float> mb = gatherMinibatch<float>(buf, {order.begin() + long(start), order.begin() + long(end)});
      model_.zeroGrads();
      LossParts l = ppoLoss(model_, mb, cfg_, true,
                            shared ? std::optional(groupAdvantageStats(*group_, mb.advantages)) : std::nullopt,
                            kickstart_coef);
      if (shared) {
        std::array<double, 1> kl{l.approx_kl};
        group_->allreduceSum(kl);
        l.approx_kl = kl[0] / group_->size();
      }
      kl_sum += l.approx_kl;
      ++kl_count;
      if (cfg_.target_kl > 0 && l.approx_kl > 1.5 * cfg_.target_kl) {
        st.early_stopped = true;  // SB3 stops before stepping on the offending minibatch
        break;
      }
      if (hook_) {
        Eigen::VectorXf g = model_.flatGrads();
        hook_(g);
        model_.setFlatGrads(g);
      }
      st.grad_norm += cfg_.max_grad_norm > 0 ? nn::clipGradNorm(params, cfg_.max_grad_norm) : nn::gradNorm(params);
      adam_.step(params);
      st.policy_loss += l.policy;
      st.value_loss += l.value;
      st.entropy_loss += l.entropy;
      st.clip_fraction += l.clip_fraction;
      st.kickstart_loss += l.kickstart;
      ++st.minibatches;
    }
    ++st.epochs;
  }
  if (st.minibatches > 0) {
    const double n = st.minibatches;
    st.policy_loss /= n;
    st.value_loss /= n;
    st.entropy_loss /= n;
    st.clip_fraction /= n;
    st.grad_norm /= n;
    st.kickstart_loss /= n;
  }
  st.approx_kl = kl_count > 0 ? kl_sum / kl_count : 0.0;
  return st;
}

CloneStats Ppo::clone(const RolloutBuffer& buf) {
  if (!buf.finished()) throw core::Error("rl", "ppo: clone() on a buffer without returns (finish() it first)");
  nn::Adam<float> adam(adamConfig(cfg_));
  core::Rng rng(deriveSeed(seed_, Stream::Teacher, 0));
  std::vector<int> order(std::size_t(buf.size()));
  std::vector<nn::ParamRef<float>> params = model_.params();
  const bool shared = group_ && group_->size() > 1;
  CloneStats st;
  st.samples = buf.size();
  for (int epoch = 0; epoch < cfg_.bc_epochs; ++epoch) {
    std::iota(order.begin(), order.end(), 0);
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[std::size_t(rng.index(i))]);
    std::array<double, 4> sums{};  // cross-entropy, value loss, agreement, minibatches
    for (std::size_t start = 0; start < order.size(); start += std::size_t(cfg_.minibatch)) {
      const std::size_t end = std::min(order.size(), start + std::size_t(cfg_.minibatch));
      const Minibatch<float> mb = gatherMinibatch<float>(buf, {order.begin() + long(start), order.begin() + long(end)});
      model_.zeroGrads();
      const CloneParts l = cloneLoss(model_, mb, cfg_, true);
      if (hook_) {
        Eigen::VectorXf g = model_.flatGrads();
        hook_(g);
        model_.setFlatGrads(g);
      }
      if (cfg_.max_grad_norm > 0) nn::clipGradNorm(params, cfg_.max_grad_norm);
      adam.step(params);
      sums[0] += l.cross_entropy;
      sums[1] += l.value;
      sums[2] += l.agreement;
      sums[3] += 1;
      ++st.minibatches;
    }
    if (shared) group_->allreduceSum(sums);
    if (epoch == 0) st.first_cross_entropy = sums[0] / sums[3];
    st.cross_entropy = sums[0] / sums[3];
    st.value_loss = sums[1] / sums[3];
    st.agreement = sums[2] / sums[3];
    ++st.epochs;
  }
  return st;
}

}  // namespace shm::rl
