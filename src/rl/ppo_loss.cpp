#include "rl/ppo_loss.hpp"

#include "core/error.hpp"
#include "rl/categorical.hpp"

#include <algorithm>
#include <cmath>

namespace shm::rl {

template <class T>
Minibatch<T> gatherMinibatch(const RolloutBuffer& buf, const std::vector<int>& idx) {
  if (!buf.finished()) throw core::Error("rl", "minibatch: the buffer has no advantages yet (finish() it first)");
  const Eigen::Index n = Eigen::Index(idx.size());
  Minibatch<T> mb;
  mb.obs.resize(buf.observations().rows(), n);
  mb.masks.resize(buf.masks().rows(), n);
  mb.actions.resize(idx.size());
  mb.teacher_actions.resize(idx.size());
  mb.old_log_probs.resize(n);
  mb.old_values.resize(n);
  mb.advantages.resize(n);
  mb.returns.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const int i = idx[std::size_t(j)];
    if (i < 0 || i >= buf.size()) throw core::Error("rl", "minibatch: index " + std::to_string(i) + " outside the buffer");
    mb.obs.col(j) = buf.observations().col(i).cast<T>();
    mb.masks.col(j) = buf.masks().col(i);
    mb.actions[std::size_t(j)] = buf.actions()[std::size_t(i)];
    mb.teacher_actions[std::size_t(j)] = buf.teacherActions()[std::size_t(i)];
    mb.old_log_probs[j] = T(buf.logProbs()[i]);
    mb.old_values[j] = T(buf.values()[i]);
    mb.advantages[j] = T(buf.advantages()[i]);
    mb.returns[j] = T(buf.returns()[i]);
  }
  return mb;
}

template <class T>
LossParts ppoLoss(ActorCritic<T>& ac, const Minibatch<T>& mb, const PpoConfig& cfg, bool gradients,
                  const std::optional<AdvantageStats>& adv_stats, double kickstart_coef) {
  const Eigen::Index n = mb.obs.cols();
  if (n == 0) throw core::Error("rl", "ppo loss: empty minibatch");
  const nn::Mat<T>& logits = ac.actor().forward(mb.obs);
  const nn::Mat<T>& values = ac.critic().forward(mb.obs);
  const nn::Mat<T> logp = maskedLogSoftmax<T>(logits, mb.masks);
  const nn::Vec<T> entropy = maskedEntropy<T>(logp, mb.masks);

  // Per-minibatch advantage normalisation with the unbiased std, as torch's .std() in SB3 / CleanRL.
  nn::Vec<T> adv = mb.advantages;
  if (adv_stats) {
    adv = (adv.array() - T(adv_stats->mean)) / (T(adv_stats->sd) + T(1e-8));
  } else if (n > 1) {
    const T mean = adv.mean();
    const T sd = std::sqrt((adv.array() - mean).square().sum() / T(n - 1));
    adv = (adv.array() - mean) / (sd + T(1e-8));
  }

  const T clip = T(cfg.clip), vclip = T(cfg.value_clip), inv_n = T(1) / T(n);
  LossParts out;
  int taught = 0;
  nn::Mat<T> dlogits = nn::Mat<T>::Zero(logits.rows(), n);
  nn::Mat<T> dvalues(1, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const int a = mb.actions[std::size_t(j)];
    const T log_ratio = logp(a, j) - mb.old_log_probs[j];
    const T ratio = std::exp(log_ratio);
    const T clipped = std::clamp(ratio, T(1) - clip, T(1) + clip);
    const T s1 = adv[j] * ratio, s2 = adv[j] * clipped;
    out.policy -= double(std::min(s1, s2));
    out.approx_kl += double((ratio - T(1)) - log_ratio);
    out.clip_fraction += std::abs(ratio - T(1)) > clip ? 1.0 : 0.0;
    out.entropy -= double(entropy[j]);
    const int teacher = mb.teacher_actions.empty() ? -1 : mb.teacher_actions[std::size_t(j)];
    if (teacher >= 0) {
      out.kickstart -= double(logp(teacher, j));
      ++taught;
    }

    T v = values(0, j);
    bool v_passes = true;  // whether dV'/dV is 1 (torch.clamp passes the gradient inside [lo, hi])
    if (vclip > 0) {
      const T d = v - mb.old_values[j];
      v_passes = d >= -vclip && d <= vclip;
      v = mb.old_values[j] + std::clamp(d, -vclip, vclip);
    }
    const T verr = v - mb.returns[j];
    out.value += double(verr * verr);

    if (!gradients) continue;
    // d(-min(s1, s2))/dlogp: -A r when the unclipped term is the minimum or r is inside the clip range.
    const bool surr_passes = s1 <= s2 || (ratio >= T(1) - clip && ratio <= T(1) + clip);
    const T g_logp = surr_passes ? -adv[j] * ratio * inv_n : T(0);
    const T g_ent = T(cfg.entropy_coef) * inv_n;  // d(ent_coef * -mean H)/dz_k = ent_coef/n * p_k (log p_k + H)
    for (Eigen::Index k = 0; k < logits.rows(); ++k) {
      if (!mb.masks(k, j)) continue;
      const T p = std::exp(logp(k, j));
      dlogits(k, j) = g_logp * ((k == a ? T(1) : T(0)) - p) + g_ent * p * (logp(k, j) + entropy[j]);
      // d(-log p_t)/dz_k = p_k - [k == t]
      if (teacher >= 0) dlogits(k, j) += T(kickstart_coef) * inv_n * (p - (k == teacher ? T(1) : T(0)));
    }
    dvalues(0, j) = v_passes ? T(cfg.value_coef) * T(2) * verr * inv_n : T(0);
  }
  out.policy /= double(n);
  out.value /= double(n);
  out.entropy /= double(n);
  out.approx_kl /= double(n);
  out.clip_fraction /= double(n);
  // The gradient above weighs each sample by 1/n, so the loss does too; the logged figure is the
  // mean over the taught samples.
  out.total = out.policy + cfg.entropy_coef * out.entropy + cfg.value_coef * out.value +
              kickstart_coef * out.kickstart / double(n);
  out.kickstart = taught > 0 ? out.kickstart / taught : 0.0;
  if (gradients) {
    ac.actor().backward(dlogits);
    ac.critic().backward(dvalues);
  }
  return out;
}

template <class T>
CloneParts cloneLoss(ActorCritic<T>& ac, const Minibatch<T>& mb, const PpoConfig& cfg, bool gradients) {
  const Eigen::Index n = mb.obs.cols();
  const int taught = int(std::count_if(mb.teacher_actions.begin(), mb.teacher_actions.end(), [](int a) { return a >= 0; }));
  if (n == 0 || taught == 0) throw core::Error("rl", "clone loss: no sample carries a teacher action");
  const nn::Mat<T>& logits = ac.actor().forward(mb.obs);
  const nn::Mat<T>& values = ac.critic().forward(mb.obs);
  const nn::Mat<T> logp = maskedLogSoftmax<T>(logits, mb.masks);
  const T inv_n = T(1) / T(taught);
  CloneParts out;
  nn::Mat<T> dlogits = nn::Mat<T>::Zero(logits.rows(), n);
  nn::Mat<T> dvalues = nn::Mat<T>::Zero(1, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const int t = mb.teacher_actions[std::size_t(j)];
    if (t < 0) continue;
    out.cross_entropy -= double(logp(t, j));
    Eigen::Index best = -1;
    for (Eigen::Index k = 0; k < logits.rows(); ++k)
      if (mb.masks(k, j) && (best < 0 || logp(k, j) > logp(best, j))) best = k;
    out.agreement += best == t ? 1.0 : 0.0;
    const T verr = values(0, j) - mb.returns[j];
    out.value += double(verr * verr);
    if (!gradients) continue;
    for (Eigen::Index k = 0; k < logits.rows(); ++k)
      if (mb.masks(k, j)) dlogits(k, j) = inv_n * (std::exp(logp(k, j)) - (k == t ? T(1) : T(0)));
    dvalues(0, j) = T(cfg.value_coef) * T(2) * verr * inv_n;
  }
  out.cross_entropy /= taught;
  out.value /= taught;
  out.agreement /= taught;
  out.total = out.cross_entropy + cfg.value_coef * out.value;
  if (gradients) {
    ac.actor().backward(dlogits);
    ac.critic().backward(dvalues);
  }
  return out;
}

template Minibatch<float> gatherMinibatch<float>(const RolloutBuffer&, const std::vector<int>&);
template Minibatch<double> gatherMinibatch<double>(const RolloutBuffer&, const std::vector<int>&);
template LossParts ppoLoss<float>(ActorCritic<float>&, const Minibatch<float>&, const PpoConfig&, bool,
                                  const std::optional<AdvantageStats>&, double);
template LossParts ppoLoss<double>(ActorCritic<double>&, const Minibatch<double>&, const PpoConfig&, bool,
                                   const std::optional<AdvantageStats>&, double);
template CloneParts cloneLoss<float>(ActorCritic<float>&, const Minibatch<float>&, const PpoConfig&, bool);
template CloneParts cloneLoss<double>(ActorCritic<double>&, const Minibatch<double>&, const PpoConfig&, bool);

}  // namespace shm::rl
