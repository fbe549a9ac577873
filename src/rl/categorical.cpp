#include "rl/categorical.hpp"

#include "core/error.hpp"

#include <cmath>
#include <limits>

namespace shm::rl {

template <class T>
nn::Mat<T> maskedLogSoftmax(const nn::Mat<T>& logits, const MaskMatrix& mask) {
  if (logits.rows() != mask.rows() || logits.cols() != mask.cols())
    throw core::Error("rl", "masked softmax: logits " + std::to_string(logits.rows()) + "x" +
                                std::to_string(logits.cols()) + " vs mask " + std::to_string(mask.rows()) + "x" +
                                std::to_string(mask.cols()));
  const T ninf = -std::numeric_limits<T>::infinity();
  nn::Mat<T> out(logits.rows(), logits.cols());
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    T mx = ninf;
    for (Eigen::Index a = 0; a < logits.rows(); ++a)
      if (mask(a, j)) mx = std::max(mx, logits(a, j));
    if (mx == ninf) throw core::Error("rl", "masked softmax: sample " + std::to_string(j) + " has no valid action");
    T sum = 0;
    for (Eigen::Index a = 0; a < logits.rows(); ++a)
      if (mask(a, j)) sum += std::exp(logits(a, j) - mx);
    const T lse = mx + std::log(sum);
    for (Eigen::Index a = 0; a < logits.rows(); ++a) out(a, j) = mask(a, j) ? logits(a, j) - lse : ninf;
  }
  return out;
}

template <class T>
nn::Vec<T> maskedEntropy(const nn::Mat<T>& log_probs, const MaskMatrix& mask) {
  nn::Vec<T> h = nn::Vec<T>::Zero(log_probs.cols());
  for (Eigen::Index j = 0; j < log_probs.cols(); ++j)
    for (Eigen::Index a = 0; a < log_probs.rows(); ++a)
      if (mask(a, j)) h[j] -= std::exp(log_probs(a, j)) * log_probs(a, j);
  return h;
}

template nn::Mat<float> maskedLogSoftmax<float>(const nn::Mat<float>&, const MaskMatrix&);
template nn::Mat<double> maskedLogSoftmax<double>(const nn::Mat<double>&, const MaskMatrix&);
template nn::Vec<float> maskedEntropy<float>(const nn::Mat<float>&, const MaskMatrix&);
template nn::Vec<double> maskedEntropy<double>(const nn::Mat<double>&, const MaskMatrix&);

}  // namespace shm::rl
