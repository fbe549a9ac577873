#include "rl/gae.hpp"

#include "core/error.hpp"

#include <limits>

namespace shm::rl {

GaeResult computeGae(const Eigen::VectorXf& rewards, const Eigen::VectorXf& values, const std::vector<bool>& ends,
                     const Eigen::VectorXf& end_values, float last_value, double gamma, double lambda) {
  const Eigen::Index n = rewards.size();
  if (values.size() != n || Eigen::Index(ends.size()) != n || end_values.size() != n)
    throw core::Error("rl", "gae: rewards, values, ends and end values differ in length (" + std::to_string(n) + ", " +
                                std::to_string(values.size()) + ", " + std::to_string(ends.size()) + ", " +
                                std::to_string(end_values.size()) + ")");
  GaeResult r{Eigen::VectorXf(n), Eigen::VectorXf(n)};
  double next_adv = 0;
  for (Eigen::Index t = n - 1; t >= 0; --t) {
    const bool end = ends[std::size_t(t)];
    const double next_value = end ? end_values[t] : (t + 1 < n ? values[t + 1] : last_value);
    const double delta = rewards[t] + gamma * next_value - values[t];
    next_adv = delta + (end ? 0.0 : gamma * lambda * next_adv);
    r.advantages[t] = float(next_adv);
    r.returns[t] = float(next_adv + values[t]);
  }
  return r;
}

double explainedVariance(const Eigen::VectorXf& values, const Eigen::VectorXf& returns) {
  const Eigen::ArrayXd y = returns.cast<double>().array();
  const Eigen::ArrayXd d = y - values.cast<double>().array();
  const double var_y = (y - y.mean()).square().mean();
  if (var_y == 0) return std::numeric_limits<double>::quiet_NaN();
  return 1.0 - (d - d.mean()).square().mean() / var_y;
}

}  // namespace shm::rl
