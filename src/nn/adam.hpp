#pragma once
// Adam (Kingma & Ba) over a list of parameter tensors, and global gradient-norm clipping. The moments
// are flat vectors in the order of the tensors, so the state can be checkpointed and restored for an
// identical resume, and the same optimiser can drive several networks (actor and critic) at once.

#include "nn/tensor.hpp"

#include <cstdint>
#include <vector>

namespace shm::nn {

struct AdamConfig {
  double lr = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-8;  // PPO uses 1e-5 (Stable-Baselines3 / CleanRL)
  bool bias_correction = true;
};

/// Everything Adam remembers between steps.
template <class T>
struct AdamState {
  std::int64_t step = 0;
  Vec<T> m, v;  // first and second moments, flat over all tensors
};

template <class T>
class Adam {
public:
  explicit Adam(AdamConfig cfg = {}) : cfg_(cfg) {}

  /// One update of every unfrozen tensor from its accumulated gradient, its step scaled by the
  /// tensor's lr_scale (frozen tensors and their moments are left alone). The first call sizes the moments; every call must pass the same tensors
  /// in the same order, else core::Error("nn").
  void step(const std::vector<ParamRef<T>>& params);

  /// Changes the learning rate (linear annealing) without touching the moments.
  void setLearningRate(double lr) { cfg_.lr = lr; }
  const AdamConfig& config() const { return cfg_; }
  const AdamState<T>& state() const { return state_; }
  /// Restores a saved state (the moments' size is checked on the next step()).
  void setState(AdamState<T> s) { state_ = std::move(s); }

private:
  AdamConfig cfg_;
  AdamState<T> state_;
};

/// Global L2 norm of all gradients of unfrozen tensors, accumulated in double.
template <class T>
double gradNorm(const std::vector<ParamRef<T>>& params);

/// Scales the gradients of unfrozen tensors so their global L2 norm is at most max_norm (PPO's 0.5);
/// returns the norm before clipping.
template <class T>
double clipGradNorm(const std::vector<ParamRef<T>>& params, double max_norm);

}  // namespace shm::nn
