#pragma once
// Per-thread scratch matrices for the layers' temporaries (patch matrices, products). Allocating
// them afresh on every call costs more than the convolutions themselves on large batches: blocks of
// megabytes come straight from mmap and every page faults on first touch. These buffers only grow,
// and being thread_local they keep forward() safe to call from several threads.

#include "nn/tensor.hpp"

#include <array>
#include <vector>

namespace shm::nn::detail {

/// A rows x cols matrix view onto the calling thread's buffer number `slot` (0-3); contents are
/// unspecified. Valid until the next scratch() call with the same slot on this thread.
template <class T>
Eigen::Map<Mat<T>> scratch(int slot, Eigen::Index rows, Eigen::Index cols) {
  thread_local std::array<std::vector<T>, 4> buffers;
  std::vector<T>& b = buffers.at(std::size_t(slot));
  if (b.size() < std::size_t(rows * cols)) b.resize(std::size_t(rows * cols));
  return Eigen::Map<Mat<T>>(b.data(), rows, cols);
}

}  // namespace shm::nn::detail
