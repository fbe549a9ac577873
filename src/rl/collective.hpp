#pragma once
// What data-parallel training needs from a group of cooperating processes (ranks), without the rl
// module knowing how they talk: dist implements it over MPI. Every call is collective: all ranks
// make the same calls in the same order, or the group deadlocks.

#include <span>
#include <string>
#include <vector>

namespace shm::rl {

class Collective {
public:
  virtual ~Collective() = default;
  /// This process's index in the group, 0 .. size() - 1.
  virtual int rank() const = 0;
  /// Number of processes in the group (1 = plain single-process training).
  virtual int size() const = 0;
  /// Replaces `values` on every rank by their element-wise sum over all ranks.
  virtual void allreduceSum(std::span<float> values) const = 0;
  /// Replaces `values` on every rank by their element-wise sum over all ranks.
  virtual void allreduceSum(std::span<double> values) const = 0;
  /// Replaces `values` on every rank by rank 0's (all ranks pass the same length).
  virtual void broadcast(std::span<float> values) const = 0;
  /// Every rank's `bytes`, in rank order, on rank 0; an empty vector on the other ranks.
  virtual std::vector<std::string> gather(const std::string& bytes) const = 0;
};

}  // namespace shm::rl
