#pragma once
// Softmax and the softmax cross-entropy loss over a batch of logits (one column per sample), computed
// with the max subtracted so large logits do not overflow.

#include "nn/tensor.hpp"

#include <vector>

namespace shm::nn {

/// Column-wise log-softmax.
template <class T>
Mat<T> logSoftmax(const Mat<T>& logits);

/// Column-wise softmax (class probabilities per sample).
template <class T>
Mat<T> softmax(const Mat<T>& logits);

/// Cross-entropy of softmax(logits) against integer labels, averaged over the batch; with per-sample
/// `weights` the average is sum(w_i l_i) / sum(w_i) (class balancing). Writes dL/dlogits to *dlogits
/// when not null. Throws core::Error("nn") on a label outside [0, classes) or mismatched sizes.
template <class T>
T softmaxCrossEntropy(const Mat<T>& logits, const std::vector<int>& labels, Mat<T>* dlogits,
                      const Vec<T>* weights = nullptr);

/// Index of the largest logit per column.
template <class T>
std::vector<int> argmax(const Mat<T>& logits);

}  // namespace shm::nn
