#include "nn/loss.hpp"

#include "core/error.hpp"

#include <cmath>

namespace shm::nn {

template <class T>
Mat<T> logSoftmax(const Mat<T>& logits) {
  Mat<T> out(logits.rows(), logits.cols());
  for (Eigen::Index n = 0; n < logits.cols(); ++n) {
    const T mx = logits.col(n).maxCoeff();
    const T lse = mx + std::log((logits.col(n).array() - mx).exp().sum());
    out.col(n) = logits.col(n).array() - lse;
  }
  return out;
}

template <class T>
Mat<T> softmax(const Mat<T>& logits) {
  return logSoftmax(logits).array().exp().matrix();
}

template <class T>
T softmaxCrossEntropy(const Mat<T>& logits, const std::vector<int>& labels, Mat<T>* dlogits, const Vec<T>* weights) {
  const Eigen::Index n = logits.cols(), k = logits.rows();
  if (Eigen::Index(labels.size()) != n || (weights && weights->size() != n))
    throw core::Error("nn", "cross-entropy: " + std::to_string(n) + " samples but " + std::to_string(labels.size()) +
                                " labels" + (weights ? " and " + std::to_string(weights->size()) + " weights" : ""));
  for (int y : labels)
    if (y < 0 || y >= k)
      throw core::Error("nn", "cross-entropy: label " + std::to_string(y) + " outside [0, " + std::to_string(k) + ")");
  const Mat<T> logp = logSoftmax(logits);
  T wsum = 0, loss = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const T w = weights ? (*weights)(i) : T(1);
    wsum += w;
    loss -= w * logp(labels[i], i);
  }
  if (wsum <= T(0)) throw core::Error("nn", "cross-entropy: sample weights sum to zero or less");
  if (dlogits) {
    // d(-log p_y)/dlogits = softmax - onehot(y), scaled by the sample's share of the weight.
    *dlogits = logp.array().exp().matrix();
    for (Eigen::Index i = 0; i < n; ++i) {
      (*dlogits)(labels[i], i) -= T(1);
      dlogits->col(i) *= (weights ? (*weights)(i) : T(1)) / wsum;
    }
  }
  return loss / wsum;
}

template <class T>
std::vector<int> argmax(const Mat<T>& logits) {
  std::vector<int> out(std::size_t(logits.cols()));
  for (Eigen::Index n = 0; n < logits.cols(); ++n) {
    Eigen::Index i;
    logits.col(n).maxCoeff(&i);
    out[std::size_t(n)] = int(i);
  }
  return out;
}

template Mat<float> logSoftmax<float>(const Mat<float>&);
template Mat<double> logSoftmax<double>(const Mat<double>&);
template Mat<float> softmax<float>(const Mat<float>&);
template Mat<double> softmax<double>(const Mat<double>&);
template float softmaxCrossEntropy<float>(const Mat<float>&, const std::vector<int>&, Mat<float>*, const Vec<float>*);
template double softmaxCrossEntropy<double>(const Mat<double>&, const std::vector<int>&, Mat<double>*,
                                            const Vec<double>*);
template std::vector<int> argmax<float>(const Mat<float>&);
template std::vector<int> argmax<double>(const Mat<double>&);

}  // namespace shm::nn
