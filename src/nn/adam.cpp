#include "nn/adam.hpp"

#include "core/error.hpp"

#include <cmath>

namespace shm::nn {

template <class T>
void Adam<T>::step(const std::vector<ParamRef<T>>& params) {
  Eigen::Index total = 0;
  for (const ParamRef<T>& r : params) total += r.param->value.size();
  if (state_.m.size() == 0 && state_.v.size() == 0) {
    state_.m = Vec<T>::Zero(total);
    state_.v = Vec<T>::Zero(total);
  }
  if (state_.m.size() != total || state_.v.size() != total)
    throw core::Error("nn", "adam: state holds " + std::to_string(state_.m.size()) + " moments but " +
                                std::to_string(total) + " parameters were passed");
  ++state_.step;
  const double t = double(state_.step);
  // Bias correction folded into the step size and epsilon as in PyTorch's implementation.
  const double c1 = cfg_.bias_correction ? 1.0 - std::pow(cfg_.beta1, t) : 1.0;
  const double c2 = cfg_.bias_correction ? 1.0 - std::pow(cfg_.beta2, t) : 1.0;
  const T b1 = T(cfg_.beta1), b2 = T(cfg_.beta2), sqrt_c2 = T(std::sqrt(c2));
  const T eps = T(cfg_.eps);
  Eigen::Index o = 0;
  for (const ParamRef<T>& r : params) {
    const Eigen::Index n = r.param->value.size();
    if (!r.frozen) {
      auto g = r.param->grad.reshaped().array();
      auto m = state_.m.segment(o, n).array();
      auto v = state_.v.segment(o, n).array();
      m = b1 * m + (T(1) - b1) * g;
      v = b2 * v + (T(1) - b2) * g.square();
      const T step_size = T(cfg_.lr * r.lr_scale / c1);
      r.param->value.reshaped().array() -= step_size * m / (v.sqrt() / sqrt_c2 + eps);
    }
    o += n;
  }
}

template <class T>
double gradNorm(const std::vector<ParamRef<T>>& params) {
  double s = 0;
  for (const ParamRef<T>& r : params)
    if (!r.frozen) s += r.param->grad.template cast<double>().squaredNorm();
  return std::sqrt(s);
}

template <class T>
double clipGradNorm(const std::vector<ParamRef<T>>& params, double max_norm) {
  const double norm = gradNorm(params);
  if (norm > max_norm) {
    // The same 1e-6 guard as torch.nn.utils.clip_grad_norm_.
    const T scale = T(max_norm / (norm + 1e-6));
    for (const ParamRef<T>& r : params)
      if (!r.frozen) r.param->grad *= scale;
  }
  return norm;
}

template class Adam<float>;
template class Adam<double>;
template double gradNorm<float>(const std::vector<ParamRef<float>>&);
template double gradNorm<double>(const std::vector<ParamRef<double>>&);
template double clipGradNorm<float>(const std::vector<ParamRef<float>>&, double);
template double clipGradNorm<double>(const std::vector<ParamRef<double>>&, double);

}  // namespace shm::nn
