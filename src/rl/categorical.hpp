#pragma once
// The masked categorical distribution over a batch of logits (one column per sample). Invalid actions
// get probability exactly 0: they are left out of the log-sum-exp rather than given a large negative
// logit, so their log-probability never enters a loss and p log p needs no 0 * inf guard.

#include "rl/buffer.hpp"

#include "nn/tensor.hpp"

namespace shm::rl {

/// Per-sample log-probabilities of all actions: logits - logsumexp over the valid ones, and
/// -infinity where `mask` is false. Every column needs at least one valid action (core::Error otherwise).
template <class T>
nn::Mat<T> maskedLogSoftmax(const nn::Mat<T>& logits, const MaskMatrix& mask);

/// Entropy -sum p log p of each column of log-probabilities from maskedLogSoftmax().
template <class T>
nn::Vec<T> maskedEntropy(const nn::Mat<T>& log_probs, const MaskMatrix& mask);

}  // namespace shm::rl
