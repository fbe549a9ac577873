#pragma once
// rl::Collective over a Communicator: what data-parallel PPO (rl::train with TrainOptions::group)
// sees of the MPI ranks.

#include "dist/communicator.hpp"
#include "rl/collective.hpp"

namespace shm::dist {

class TrainingGroup final : public rl::Collective {
public:
  /// A view of `comm`, which must outlive it.
  explicit TrainingGroup(const Communicator& comm) : comm_(comm) {}

  /// The communicator's rank.
  int rank() const override { return comm_.rank(); }
  /// The communicator's size.
  int size() const override { return comm_.size(); }
  /// Sum over the ranks, in place.
  void allreduceSum(std::span<float> values) const override { comm_.allreduceSum(values); }
  /// Sum over the ranks, in place.
  void allreduceSum(std::span<double> values) const override { comm_.allreduceSum(values); }
  /// Rank 0's values on every rank.
  void broadcast(std::span<float> values) const override { comm_.broadcast(values, 0); }
  /// Every rank's bytes on rank 0.
  std::vector<std::string> gather(const std::string& bytes) const override { return comm_.gather(bytes); }

private:
  const Communicator& comm_;
};

}  // namespace shm::dist
